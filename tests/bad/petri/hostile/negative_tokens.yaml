name: n
places:
  - {id: p, tokens: -1}
transitions:
  - {id: t, inputs: {p: 1}}
