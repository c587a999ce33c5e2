units: {length: mm, angle: deg}
orientation: axis_angles
law: quintic
dt: 1.0e-12
points:
  - [0, 0, 0, 600, 90, 90, 90]
  - [10, 0, 0, 620, 90, 90, 90]
