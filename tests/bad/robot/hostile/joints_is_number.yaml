name: r
convention: standard
joints: 3
