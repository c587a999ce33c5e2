# The two-robot cell (examples/cells/two_robot_cell.yaml, textbook §13.1: two stations
# linked by a transfer table) with a design block: where should each UR5 stand, and
# where along the line should the transfer table T1 be? Robot R1 serves H1, TO1 and T1;
# R2 serves T1, TO2, TO3 and H2. Each robot is screened with the points of its own
# station, and every candidate is planned, verified and timed as a whole cell: the
# slowest station sets the cycle time. `robocell cell design` searches it
# (docs/design.md, "Several robots"); everything above `design:` is the cell as written.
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
design:
  bases:                                           # each robot's place, by its id (robots[].id)
    - {id: R1, x: [-100, 100], y: [-100, 100]}
    - {id: R2, x: [1100, 1300], y: [-100, 100]}
  equipment:
    - {id: T1, x: [500, 700]}                      # the transfer table between the two robots
  objective: {pareto: [energy, footprint_area]}
  search: {method: cma, budget: 30, seed: 1, population: 6, top: 3}

