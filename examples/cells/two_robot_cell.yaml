# A cell with two robots and a transfer position (textbook §13.1): a line of three machines.
# Robot R1 takes blanks from the input store H1 and serves the machining centre TO1; it
# puts the part from TO1 on the transfer table T1. Robot R2 takes it there and serves
# the lathe-side machines TO2 and TO3, then puts the finished part into the output store
# H2. Both robots are Universal Robots UR5 arms (zoo `ur5`, reach 850 mm) with end
# grippers; the layout is a realistic one for that arm, not from the textbook.
#
# Each robot is planned as a one-robot cell of its own equipment group (its scene, IK
# branch, splines and drive forces); the two nets are joined at T1 — R1's put moves a
# token T1_free → T1_holds, R2's take moves it back — and the whole cell is verified
# and timed on the joined net: the slowest robot's station sets the cycle time.
name: two-robot cell with a transfer position
description: Two 6R robots serving three machines in a line, linked by a transfer table
units: {length: mm, angle: deg}
robots:
  - id: R1
    model: ur5
    base: {xyz: [0, 0, 0]}
    tool: {xyz: [0, 0, 120]}
    speed_fraction: 0.8
    acceleration_fraction: 0.6
    posture: [0, -90, 90, -90, -90, 0]
    default_acceleration: 8
    serves: [H1, TO1, T1]
  - id: R2
    model: ur5
    base: {xyz: [1200, 0, 0]}
    tool: {xyz: [0, 0, 120]}
    speed_fraction: 0.8
    acceleration_fraction: 0.6
    posture: [180, -90, 90, -90, -90, 0]
    default_acceleration: 8
    serves: [T1, TO2, TO3, H2]
grippers:
  - {id: G1, type: end, open_time: 0.4, close_time: 0.4, mass: 1.2}
part: {blank_mass: 1.5, finished_mass: 1.2, size: [60, 60, 80]}
equipment:
  - {id: H1, kind: input_store, name: input store, frame: {xyz: [0, 520, 0], rotation: -90}, point: [0, 0, 300], zone_group: 10}
  - {id: TO1, kind: machine, machine: vertical_mill, name: machining centre 1, frame: {xyz: [0, -540, 0], rotation: 90},
     point: [0, 0, 420], zone_group: 60, processing_time: 40}
  - {id: T1, kind: transfer_table, name: transfer table, frame: {xyz: [600, 0, 0], rotation: 180}, point: [0, 0, 300],
     zone_group: 10, capacity: 1}
  - {id: TO2, kind: machine, machine: vertical_mill, name: machining centre 2, frame: {xyz: [1200, -540, 0], rotation: 90},
     point: [0, 0, 420], zone_group: 60, processing_time: 30}
  - {id: TO3, kind: machine, machine: vertical_mill, name: machining centre 3, frame: {xyz: [1760, 0, 0], rotation: 180},
     point: [0, 0, 420], zone_group: 60, processing_time: 25}
  - {id: H2, kind: output_store, name: output store, frame: {xyz: [1200, 520, 0], rotation: -90}, point: [0, 0, 250], zone_group: 10}
floor: 0
route: [TO1, TO2, TO3]
input: H1
output: H2
scene: one_gripper
motion: {family: 4-3-4, departure: spline, variants: true}
criterion: duration
