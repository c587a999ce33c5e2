name: bad design
robot: {model: ur5}
equipment:
  - {id: H1, kind: input_store, frame: {xyz: [500, 0, 0], rotation: 180}}
  - {id: M1, kind: machine, frame: {xyz: [0, 500, 0], rotation: -90}, processing_time: 5}
  - {id: H2, kind: output_store, frame: {xyz: [0, -500, 0], rotation: 90}}
route: [M1]
input: H1
output: H2
design:
  bases:
    - {id: R1, x: [-100, 100]}
