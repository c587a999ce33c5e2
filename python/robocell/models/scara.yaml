# SCARA R-R-P-R arm, Adept Cobra s600 geometry (standard DH).
# Kinematics (d1 = 0.387 m, a1 = 0.325 m, a2 = 0.275 m, alpha2 = 180° so that z2 points
# down and the quill stroke q3 > 0 moves the tool DOWN) as in Corke's Robotics Toolbox
# model `Cobra600` (file roboticstoolbox/models/DH/Cobra600.py).
# Joint ranges and maximum joint speeds: Adept Cobra s600 data sheet (J1 ±105°,
# J2 ±157.5°, J3 210 mm, J4 ±360°; 386°/s, 720°/s, 1100 mm/s, 1200°/s) — quoted from
# the data sheet as remembered, not re-verified against a copy; RTB uses narrower
# J1 ±50°, J2 ±88°.
# Inertial data: NOT published by Adept; the values below are ILLUSTRATIVE (robot mass
# ~41 kg, mostly in the base, which does not move).
name: scara
description: SCARA RRPR arm (Adept Cobra s600 geometry)
source: >-
  Kinematics: P. Corke, Robotics Toolbox for Python, model Cobra600 (Adept Cobra 600,
  standard DH). Ranges and speeds: Adept Cobra s600 data sheet. Inertial data
  illustrative (not published).
convention: standard
units: {length: m, angle: deg}
gravity: [0, 0, -9.81]
# Named configurations: RTB Cobra600's qz and qr (both all zeros: arm stretched along x0).
configs:
  qz: [0, 0, 0, 0]
  qr: [0, 0, 0, 0]
joints:
  - name: j1
    theta: q
    s: 0.387
    a: 0.325
    alpha: 0
    limits: [-105, 105]
    velocity_limit: 386
    link:                       # inner arm, frame 1 at the elbow axis
      mass: 6.0
      com: [-0.16, 0, 0]
      inertia: [0.01, 0.06, 0.06, 0, 0, 0]
  - name: j2
    theta: q
    s: 0
    a: 0.275
    alpha: 180
    limits: [-157.5, 157.5]
    velocity_limit: 720
    link:                       # outer arm incl. quill drive, frame 2 on the quill axis
      mass: 4.0
      com: [-0.10, 0, 0]
      inertia: [0.005, 0.03, 0.03, 0, 0, 0]
  - name: j3
    theta: 0
    s: q
    a: 0
    alpha: 0
    limits: [0, 0.210]
    velocity_limit: 1.1         # m/s
    link:                       # quill (spline shaft), 0.3 m long, frame 3 at its lower end
      mass: 1.0
      com: [0, 0, -0.15]
      inertia: [0.0075, 0.0075, 0.0001, 0, 0, 0]
  - name: j4
    theta: q
    s: 0
    a: 0
    alpha: 0
    limits: [-360, 360]
    velocity_limit: 1200
    link:                       # tool flange
      mass: 0.3
      com: [0, 0, 0]
      inertia: [0.0002, 0.0002, 0.0002, 0, 0, 0]
