name: bad
convention: standard
units: {length: mm, angle: deg}
configs:
  up: [0, 0.2, 0]   # 0.2 m written in a mm file
joints:
  - {theta: q, s: 0, a: 250, alpha: 0, limits: [-170, 170]}
  - {theta: 0, s: q, a: 0, alpha: 0, limits: [100, 600]}
  - {theta: q, s: 0, a: 150, alpha: 0, limits: [-120, 120]}
