points: 1
points: 2
