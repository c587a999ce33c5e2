# The textbook's multi-position cell (figs. 16.9–16.10, §16.2.2): one robot serves two
# machines TO1 and TO2; the input store H1 always holds a blank, the output store H2
# always has room. Robot: Universal Robots UR5 (zoo `ur5`) with an end gripper.
# Dimensions are a realistic layout for that arm (reach 850 mm), not from the textbook.
name: two-machine cell (fig. 16.9)
description: One 6R robot tending two vertical machining centres from an input and an output store
units: {length: mm, angle: deg}
robot:
  model: ur5
  base: {xyz: [0, 0, 0]}
  tool: {xyz: [0, 0, 120]}          # gripper centre 120 mm beyond the flange
  speed_fraction: 0.8
  acceleration_fraction: 0.6
  posture: [0, -90, 90, -90, -90, 0]      # preferred branch: elbow up, wrist not flipped
  default_acceleration: 8           # rad/s², the zoo file gives no acceleration limits
  io: {output: {G1.close: 1}}
grippers:
  - {id: G1, type: end, open_time: 0.4, close_time: 0.4, mass: 1.2}
part: {blank_mass: 1.5, finished_mass: 1.2, size: [60, 60, 80]}
equipment:
  - {id: H1, kind: input_store, name: input store, frame: {xyz: [0, 520, 0], rotation: -90}, point: [0, 0, 300], zone_group: 10}
  - {id: TO1, kind: machine, machine: vertical_mill, name: machining centre 1, frame: {xyz: [560, 0, 0], rotation: 180},
     point: [0, 0, 420], zone_group: 60, processing_time: 40}
  - {id: TO2, kind: machine, machine: vertical_mill, name: machining centre 2, frame: {xyz: [0, -540, 0], rotation: 90},
     point: [0, 0, 420], zone_group: 60, processing_time: 30}
  - {id: H2, kind: output_store, name: output store, frame: {xyz: [-360, 360, 0], rotation: -45}, point: [0, 0, 250], zone_group: 10}
floor: 0
route: [TO1, TO2]
input: H1
output: H2
scene: one_gripper
motion: {family: 4-3-4, departure: spline, variants: true}
criterion: duration
