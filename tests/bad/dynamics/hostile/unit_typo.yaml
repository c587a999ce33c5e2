type: quintic
unit: {angle: deg}
q0: [0, 0]
q1: [1, 1]
T: 1
