name: bad
convention: standard
units: {length: m, angle: deg}
configs:
  qz: [0, 0]
  qr: [0, 90, 0]
joints:
  - {theta: q, s: 0, a: 0.5, alpha: 0, limits: [-90, 90]}
  - {theta: q, s: 0, a: 0.4, alpha: 0, limits: [-120, 120]}
