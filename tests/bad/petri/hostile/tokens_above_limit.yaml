name: n
places:
  - {id: p, tokens: 5000000000}
transitions:
  - {id: t, inputs: {p: 1}}
