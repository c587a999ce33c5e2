name: catcher on the first machine
robot: {model: ur5}
equipment:
  - {id: H1, kind: input_store, frame: {xyz: [0, 500, 0]}}
  - {id: TO1, kind: machine, unloader: catcher, frame: {xyz: [500, 0, 0]}}
  - {id: TO2, kind: machine, frame: {xyz: [0, -500, 0]}}
  - {id: H2, kind: output_store, frame: {xyz: [-500, 0, 0]}}
route: [TO1, TO2]
input: H1
output: H2
