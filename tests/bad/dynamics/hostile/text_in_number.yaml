type: quintic
q0: [0, 0]
q1: [1, 1]
T: fast
