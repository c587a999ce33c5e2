name: r
convention: standard
units: {length: m, angle: deg}
joints:
  - {theta: q, s: 0, a: 1e400, alpha: 0}
  - {theta: q, s: 0, a: 0.4, alpha: 0}
