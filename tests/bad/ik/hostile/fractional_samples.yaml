segments:
  - {type: line, from: [0.4, 0.1, 0], to: [0.5, 0.2, 0], duration: 1, samples: 2.5}
