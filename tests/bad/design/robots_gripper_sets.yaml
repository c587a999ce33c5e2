name: bad design (two robots)
robots:
  - {id: R1, model: ur5, serves: [H1, TO1, T1]}
  - {id: R2, model: ur5, base: {xyz: [1200, 0, 0]}, serves: [T1, TO2, H2]}
equipment:
  - {id: H1, kind: input_store, frame: {xyz: [0, 520, 0]}, point: [0, 0, 300]}
  - {id: TO1, kind: machine, frame: {xyz: [0, -540, 0]}, point: [0, 0, 420]}
  - {id: T1, kind: transfer_table, frame: {xyz: [600, 0, 0]}, point: [0, 0, 300]}
  - {id: TO2, kind: machine, frame: {xyz: [1200, -540, 0]}, point: [0, 0, 420]}
  - {id: H2, kind: output_store, frame: {xyz: [1200, 520, 0]}, point: [0, 0, 250]}
route: [TO1, TO2]
input: H1
output: H2
design:
  bases: [{id: R1, x: [-100, 100]}]
  grippers: [[G1]]
