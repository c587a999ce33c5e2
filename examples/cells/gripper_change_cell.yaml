# The two-machine cell with a gripper change (§12.2): the blank and the machined part need
# different jaws, so the robot has two grippers on a tool stand TS and one on the arm at
# a time. G1 holds blanks, G2 the parts from TO1 and TO2. In the one-gripper cycle
# (unload TO2, put H2, unload TO1, load TO2, take H1, load TO1) the robot changes to G1
# before taking the blank and back to G2 before unloading TO2: two changes per cycle,
# planned as moves to the stand and timed with `change_time`. The net has a tool-changer
# module (G1 on the arm / G2 on the arm), so an order that grips with the gripper on the
# stand is a deadlock the verification names.
name: two-machine cell with a gripper change
description: One 6R robot, two machines, two grippers changed at a tool stand
units: {length: mm, angle: deg}
robot:
  model: ur5
  base: {xyz: [0, 0, 0]}
  tool: {xyz: [0, 0, 120]}
  speed_fraction: 0.8
  acceleration_fraction: 0.6
  posture: [0, -90, 90, -90, -90, 0]
  default_acceleration: 8
grippers:
  - {id: G1, type: end, open_time: 0.4, close_time: 0.4, mass: 1.2, handles: [blank]}
  - {id: G2, type: end, open_time: 0.4, close_time: 0.4, mass: 1.0, handles: [TO1, TO2]}
tool_changer: {station: TS, change_time: 3.0}
part: {blank_mass: 1.5, finished_mass: 1.2, size: [60, 60, 80]}
equipment:
  - {id: H1, kind: input_store, name: input store, frame: {xyz: [0, 520, 0], rotation: -90}, point: [0, 0, 300], zone_group: 10}
  - {id: TO1, kind: machine, machine: vertical_mill, name: machining centre 1, frame: {xyz: [560, 0, 0], rotation: 180},
     point: [0, 0, 420], zone_group: 60, processing_time: 40}
  - {id: TO2, kind: machine, machine: vertical_mill, name: machining centre 2, frame: {xyz: [0, -540, 0], rotation: 90},
     point: [0, 0, 420], zone_group: 60, processing_time: 30}
  - {id: H2, kind: output_store, name: output store, frame: {xyz: [-360, 360, 0], rotation: -45}, point: [0, 0, 250], zone_group: 10}
  - {id: TS, kind: tool_stand, name: tool stand, frame: {xyz: [-420, -300, 0], rotation: 35}, point: [0, 0, 300], zone_group: 10}
floor: 0
route: [TO1, TO2]
input: H1
output: H2
scene: one_gripper
motion: {family: 4-3-4, departure: spline, variants: true}
criterion: duration
