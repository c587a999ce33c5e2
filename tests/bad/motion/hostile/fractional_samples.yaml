# A 4-3-4 move of a 3-joint arm between two machines (textbook §15.3):
# A_H (start), A_Y (departure), A_П (approach), A_K (end), in degrees.
units: deg
joints: [q1, q2, q3]
family: 4-3-4
times: [0, 0.4, 2.1, 2.5]        # s
points:
  - [0, -30, 45]     # A_H
  - [2, -26, 43]     # A_Y
  - [85, 10, -20]    # A_П
  - [90, 12, -22]    # A_K
limits:
  qd_max: [90, 90, 120]          # deg/s
  qdd_max: [300, 300, 400]       # deg/s²
  q_min: [-170, -120, -150]
  q_max: [170, 120, 150]
scale: uniform                   # shortest duration within qd_max/qdd_max
samples: 2.5
