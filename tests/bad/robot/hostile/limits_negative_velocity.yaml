name: r
convention: standard
units: {length: m, angle: deg}
joints:
  - {theta: q, s: 0, a: 0.5, alpha: 0, velocity_limit: -5}
  - {theta: q, s: 0, a: 0.4, alpha: 0}
