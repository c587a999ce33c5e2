name: n
places:
  - {id: p, tokens: 9999999999999999999999999999999999999999}
transitions:
  - {id: t, inputs: {p: 1}}
