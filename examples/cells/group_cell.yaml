# A group cell (§11: one robot serving a group of machines): five vertical machining
# centres M1…M5 in process order around a 6R arm, an input store H1, an output store H2
# and an intermediate storage position S1 next to M1. Two end grippers on the arm, so
# all three service scenes of §13.2 apply; `scene: auto` plans them all and keeps the
# fastest. Layout: every station on a circle of 520–560 mm around the robot base.
# Each machine's body is two obstacle boxes in its frame (X toward the robot): the
# column behind the work zone and the table under the part; the robot's tool and arm
# keep robot.clearance (20 mm) from them, a carried part adds half its size.
name: five-machine group cell
description: One robot with two grippers serving five machining centres in a ring
units: {length: mm, angle: deg}
robot:
  model: ur5
  tool: {xyz: [0, 0, 120]}
  speed_fraction: 0.8
  acceleration_fraction: 0.6
  posture: [0, -90, 90, -90, -90, 0]
  default_acceleration: 8
grippers:
  - {id: G1, type: end, open_time: 0.4, close_time: 0.4, mass: 1.0}
  - {id: G2, type: end, open_time: 0.4, close_time: 0.4, mass: 1.0}
part: {blank_mass: 1.0, finished_mass: 0.8, size: [60, 60, 80]}
equipment:
  - {id: H1, kind: input_store, frame: {xyz: [-368, 368, 0], rotation: -45}, point: [0, 0, 300]}
  - {id: M1, kind: machine, machine: vertical_mill, frame: {xyz: [0, 560, 0], rotation: -90}, point: [0, 0, 420], processing_time: 25,
     obstacles: [{name: column, min: [-420, -250, 0], max: [-200, 250, 1400]}, {name: table, min: [-120, -150, 0], max: [120, 150, 370]}]}
  - {id: M2, kind: machine, machine: vertical_mill, frame: {xyz: [396, 396, 0], rotation: -135}, point: [0, 0, 420], processing_time: 35,
     obstacles: [{name: column, min: [-420, -250, 0], max: [-200, 250, 1400]}, {name: table, min: [-120, -150, 0], max: [120, 150, 370]}]}
  - {id: M3, kind: machine, machine: vertical_mill, frame: {xyz: [560, 0, 0], rotation: 180}, point: [0, 0, 420], processing_time: 30,
     obstacles: [{name: column, min: [-420, -250, 0], max: [-200, 250, 1400]}, {name: table, min: [-120, -150, 0], max: [120, 150, 370]}]}
  - {id: M4, kind: machine, machine: vertical_mill, frame: {xyz: [396, -396, 0], rotation: 135}, point: [0, 0, 420], processing_time: 40,
     obstacles: [{name: column, min: [-420, -250, 0], max: [-200, 250, 1400]}, {name: table, min: [-120, -150, 0], max: [120, 150, 370]}]}
  - {id: M5, kind: machine, machine: vertical_mill, frame: {xyz: [0, -560, 0], rotation: 90}, point: [0, 0, 420], processing_time: 20,
     obstacles: [{name: column, min: [-420, -250, 0], max: [-200, 250, 1400]}, {name: table, min: [-120, -150, 0], max: [120, 150, 370]}]}
  - {id: H2, kind: output_store, frame: {xyz: [-368, -368, 0], rotation: 45}, point: [0, 0, 250]}
  - {id: S1, kind: storage, frame: {xyz: [-520, 0, 0], rotation: 0}, point: [0, 0, 300]}
floor: 0
route: [M1, M2, M3, M4, M5]
input: H1
output: H2
storage: [S1]
scene: auto
motion: {variants: true}
