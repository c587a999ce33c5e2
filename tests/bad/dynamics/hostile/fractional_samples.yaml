type: quintic
q0: [0, 0]
q1: [1, 1]
T: 1
samples: 2.5
