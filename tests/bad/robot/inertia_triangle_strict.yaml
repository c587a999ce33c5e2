# Link 1's principal moments 0.01, 0.02, 0.05 break I1 + I2 >= I3 and the file asks for the
# strict check, so it is refused (without `inertia_check: strict` it loads with a warning).
name: triangle_strict
inertia_check: strict
joints:
  - theta: q
    s: 0
    a: 0.3
    alpha: 0
    link: {mass: 1, com: [-0.15, 0, 0], inertia: [0.01, 0.02, 0.05, 0, 0, 0]}
