name: an obstacle box with min above max
robot: {model: ur5}
equipment:
  - {id: H1, kind: input_store, frame: {xyz: [0, 520, 0]}, point: [0, 0, 300]}
  - {id: TO1, kind: machine, frame: {xyz: [560, 0, 0], rotation: 180}, point: [0, 0, 420],
     obstacles: [{name: column, min: [-420, 250, 0], max: [-200, -250, 1400]}]}
  - {id: H2, kind: output_store, frame: {xyz: [-360, 360, 0]}, point: [0, 0, 250]}
route: [TO1]
input: H1
output: H2
