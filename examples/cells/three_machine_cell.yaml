# A cell where the order of the robot's moves matters (robotic-cell scheduling): one 6R arm
# with one gripper tends three short operations (M1 8 s, M2 14 s, M3 6 s — say deburring,
# washing, inspection) on a ring around it. `scene: optimal` searches every 1-unit cycle
# on the travel times planned from this layout and keeps the best one planned in full;
# here the textbook's one-gripper scene (serve the machines in reverse process order)
# ties with A0 A2 A1 A3 at the search's lower bound, so the search proves it optimal.
# `robocell cell optimize` prints the ranking and the gap.
name: three-machine cell
description: One 6R robot with one gripper tending three machines of unequal processing times
units: {length: mm, angle: deg}
robot:
  model: ur5
  tool: {xyz: [0, 0, 120]}
  speed_fraction: 0.8
  acceleration_fraction: 0.6
  posture: [0, -90, 90, -90, -90, 0]
  default_acceleration: 8
grippers:
  - {id: G1, type: end, open_time: 0.4, close_time: 0.4, mass: 1.2}
part: {blank_mass: 1.5, finished_mass: 1.2, size: [60, 60, 80]}
equipment:
  - {id: H1, kind: input_store, frame: {xyz: [-368, 368, 0], rotation: -45}, point: [0, 0, 300], zone_group: 10}
  - {id: M1, kind: machine, machine: vertical_mill, frame: {xyz: [0, 560, 0], rotation: -90}, point: [0, 0, 420], zone_group: 60, processing_time: 8}
  - {id: M2, kind: machine, machine: vertical_mill, frame: {xyz: [560, 0, 0], rotation: 180}, point: [0, 0, 420], zone_group: 60, processing_time: 14}
  - {id: M3, kind: machine, machine: vertical_mill, frame: {xyz: [0, -560, 0], rotation: 90}, point: [0, 0, 420], zone_group: 60, processing_time: 6}
  - {id: H2, kind: output_store, frame: {xyz: [-368, -368, 0], rotation: 45}, point: [0, 0, 250], zone_group: 10}
floor: 0
route: [M1, M2, M3]
input: H1
output: H2
scene: optimal
motion: {family: 4-3-4, departure: spline, variants: true}
criterion: duration
