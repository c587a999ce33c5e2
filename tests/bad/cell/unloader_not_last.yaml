name: catcher on the first machine
robot: {model: ur5}
equipment:
  - {id: H1, kind: input_store}
  - {id: TO1, kind: machine, unloader: catcher}
  - {id: TO2, kind: machine}
  - {id: H2, kind: output_store}
route: [TO1, TO2]
input: H1
output: H2
