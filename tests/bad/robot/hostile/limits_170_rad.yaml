name: r
convention: standard
units: {length: m, angle: rad}
joints:
  - {theta: q, s: 0, a: 0.5, alpha: 0, limits: [-170, 170]}
  - {theta: q, s: 0, a: 0.4, alpha: 0}
