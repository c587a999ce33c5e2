unit: {length: m, angle: rad}
poses:
  - {t: 0, xyz: [0.4, 0.1, 0]}
  - {t: 1, xyz: [0.5, 0.2, 0]}
