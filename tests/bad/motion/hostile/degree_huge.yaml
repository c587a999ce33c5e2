joints: [a]
degrees: [1000]
times: [0, 1]
knots:
  - [0]
  - [1]
