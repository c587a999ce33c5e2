# A cell whose best base position is known by symmetry: an input store, a machine and an
# output store on a circle of radius 700 mm, 120° apart, each facing the centre; the
# approach points lie near the edge of the UR5's reach, so only a base near the centre
# reaches all three.
name: symmetric cell
units: {length: mm, angle: deg}
robot:
  model: ur5
  base: {xyz: [100, 0, 0]}
  tool: {xyz: [0, 0, 120]}
  posture: [0, -90, 90, -90, -90, 0]
  default_acceleration: 8
grippers:
  - {id: G1, type: end, open_time: 0.4, close_time: 0.4, mass: 1.0}
part: {blank_mass: 1.0, finished_mass: 1.0}
equipment:
  - {id: H1, kind: input_store, frame: {xyz: [680, 0, 0], rotation: 180}, point: [0, 0, 300]}
  - {id: M1, kind: machine, machine: vertical_mill, frame: {xyz: [-340, 588.897, 0], rotation: -60}, point: [0, 0, 300], processing_time: 5}
  - {id: H2, kind: output_store, frame: {xyz: [-340, -588.897, 0], rotation: 60}, point: [0, 0, 300]}
route: [M1]
input: H1
output: H2
scene: one_gripper
design:
  base: {x: [-100, 100], y: [-100, 100]}
  search: {method: grid, grid: 3, budget: 9, top: 2}
