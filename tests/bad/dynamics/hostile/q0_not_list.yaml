type: quintic
q0: 5
q1: [1, 1]
T: 1
