poses: {t: 0, xyz: [0.4, 0.1, 0]}
