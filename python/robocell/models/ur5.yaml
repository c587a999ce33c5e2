# Universal Robots UR5 (CB3), standard DH as published by Universal Robots.
# Kinematics: UR "DH parameters for calculations of kinematics and dynamics" (UR support
# article; also the CB3 user manual's DH table, "UR5 serie 3"):
#   d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823 m,
#   alpha = 90, 0, 0, 90, -90, 0 deg.
# Masses and centres of mass (in the DH link frames): same UR article, UR5 rows:
#   3.7, 8.393, 2.33, 1.219, 1.219, 0.1879 kg. (ur_description's older URDF has
#   2.275 kg for link 3; the UR article's 2.33 kg is used here.)
# Inertia tensors: NOT published by UR for the UR5 (UR notes they are negligible for the
# small arms). The values below are APPROXIMATE: uniform solid cylinders (r = 0.06 m for
# the upper arm, 0.05 m for the forearm, along x_i) and solid spheres (links 1, 4, 5, 6).
# Limits: CB3 data sheet, ±360° on every joint, 180°/s every joint; effort limits
# 150 N·m (joints 1-3, size-3 drives) and 28 N·m (joints 4-6, size-1 drives) as in
# ur_description's joint_limits.
name: ur5
description: Universal Robots UR5 (CB3), standard DH
source: >-
  Universal Robots, "DH parameters for calculations of kinematics and dynamics"
  (support article, UR5 table: DH, masses, centres of mass); CB3 user manual DH table
  "UR5 serie 3"; UR5 CB3 data sheet (ranges, speeds). Inertias approximate (cylinders and
  spheres), not published by UR.
convention: standard
units: {length: m, angle: deg}
gravity: [0, 0, -9.81]
# Named configurations: RTB UR5's qz and qr.
configs:
  qz: [0, 0, 0, 0, 0, 0]
  qr: [180, 0, 0, 0, 90, 0]
joints:
  - name: shoulder_pan
    theta: q
    s: 0.089159
    a: 0
    alpha: 90
    limits: [-360, 360]
    velocity_limit: 180
    effort_limit: 150
    link: {mass: 3.7, com: [0, -0.02561, 0.00193], inertia: [0.00533, 0.00533, 0.00533, 0, 0, 0]}
  - name: shoulder_lift
    theta: q
    s: 0
    a: -0.425
    alpha: 0
    limits: [-360, 360]
    velocity_limit: 180
    effort_limit: 150
    link: {mass: 8.393, com: [0.2125, 0, 0.11336], inertia: [0.01511, 0.13388, 0.13388, 0, 0, 0]}
  - name: elbow
    theta: q
    s: 0
    a: -0.39225
    alpha: 0
    limits: [-360, 360]
    velocity_limit: 180
    effort_limit: 150
    link: {mass: 2.33, com: [0.15, 0, 0.0265], inertia: [0.00291, 0.03133, 0.03133, 0, 0, 0]}
  - name: wrist_1
    theta: q
    s: 0.10915
    a: 0
    alpha: 90
    limits: [-360, 360]
    velocity_limit: 180
    effort_limit: 28
    link: {mass: 1.219, com: [0, -0.0018, 0.01634], inertia: [0.000987, 0.000987, 0.000987, 0, 0, 0]}
  - name: wrist_2
    theta: q
    s: 0.09465
    a: 0
    alpha: -90
    limits: [-360, 360]
    velocity_limit: 180
    effort_limit: 28
    link: {mass: 1.219, com: [0, 0.0018, 0.01634], inertia: [0.000987, 0.000987, 0.000987, 0, 0, 0]}
  - name: wrist_3
    theta: q
    s: 0.0823
    a: 0
    alpha: 0
    limits: [-360, 360]
    velocity_limit: 180
    effort_limit: 28
    link: {mass: 0.1879, com: [0, 0, -0.001159], inertia: [0.000106, 0.000106, 0.000106, 0, 0, 0]}
