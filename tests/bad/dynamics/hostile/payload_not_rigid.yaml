type: quintic
q0: [0, 0]
q1: [1, 1]
T: 1
payload: {mass: 1, inertia: [0.01, 0.01, 1.0, 0, 0, 0]}
