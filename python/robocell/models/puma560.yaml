# Unimation Puma 560, standard DH (Paul's link twists, "righty" zero pose: arm L-shaped,
# upper arm horizontal along x0, forearm vertical).
# Kinematics, joint ranges, link masses/COMs/inertias, armature inertias, gear ratios and
# friction: P. Corke, Robotics Toolbox for Python, model `Puma560`
# (roboticstoolbox/models/DH/Puma560.py): kinematic and dynamic parameters from
# P. Corke & B. Armstrong-Helouvry, "A search for consensus among model parameters
# reported for the PUMA 560 robot", ICRA 1994 (d3 = 150.05 mm); joint ranges from
# Wang & Chen, IEEE Trans. RA 7(4) 1991.
# The shoulder height 26.45 in = 0.67183 m above the mounting surface (RTB 1.5 d1; older
# RTB versions round it to 0.672 m) is written here as
# the `base` transform, so frame 0 is at the shoulder as in Paul/Craig; T_0n includes it.
# m1 = 0: Armstrong found no value; it does not enter the dynamics (link 1 only rotates
# about z0, its inertia about that axis is Iyy = 0.35 in frame 1, whose y1 is along z0).
# CHANGED to make the tensors physically realisable (robocell checks the triangle
# inequality of principal moments):
#   link 1: RTB [0, 0.35, 0] -> [0.175, 0.35, 0.175] (Ixx, Izz never enter the dynamics,
#           link 1 only ever spins about y1);
#   link 3: RTB Izz = 0.0125 -> 0.020 (0.066 + 0.0125 < 0.086 violated I1 + I2 >= I3; this
#           changes joint-4-axis dynamics slightly — compare with RTB's rne with care).
# Motor: RTB's gear ratios are signed (motor direction); magnitudes are given here.
# Friction is JOINT SIDE, converted from RTB's motor-side values:
#   viscous = B·G^2, coulomb = mean(|Tc+|, |Tc-|)·|G|.
# No velocity/effort limits: none in the cited sources.
name: puma560
description: Unimation Puma 560 (standard DH, Corke & Armstrong-Helouvry parameters)
source: >-
  P. Corke, Robotics Toolbox for Python, model Puma560; P. Corke and B. Armstrong-Helouvry,
  A search for consensus among model parameters reported for the PUMA 560 robot,
  Proc. IEEE ICRA 1994, pp. 1608-1613; joint limits from Wang & Chen, IEEE Trans. Robotics
  and Automation 7(4), 1991.
convention: standard
units: {length: m, angle: deg}
gravity: [0, 0, -9.81]
base: {xyz: [0, 0, 0.67183], rpy: [0, 0, 0]}
# Named configurations: RTB Puma560's qz, qr (ready: arm straight up), qs (stretched:
# arm horizontal) and qn (nominal: a dextrous working pose). RTB writes qn's q3 as
# +180°, outside the q3 range [-225, 45]; -180° is the same joint angle and inside.
configs:
  qz: [0, 0, 0, 0, 0, 0]
  qr: [0, 90, -90, 0, 0, 0]
  qs: [0, 0, -90, 0, 0, 0]
  qn: [0, 45, -180, 0, 45, 0]
joints:
  - name: q1
    theta: q
    s: 0
    a: 0
    alpha: 90
    limits: [-160, 160]
    link: {mass: 0.0, com: [0, 0, 0], inertia: [0.175, 0.35, 0.175, 0, 0, 0]}
    motor: {inertia: 200.0e-6, gear_ratio: 62.6111}
    friction: {viscous: 5.8018, coulomb: 25.9836}
  - name: q2
    theta: q
    s: 0
    a: 0.4318
    alpha: 0
    limits: [-45, 225]
    link: {mass: 17.4, com: [-0.3638, 0.006, 0.2275], inertia: [0.13, 0.524, 0.539, 0, 0, 0]}
    motor: {inertia: 200.0e-6, gear_ratio: 107.815}
    friction: {viscous: 9.4969, coulomb: 10.6198}
  - name: q3
    theta: q
    s: 0.15005
    a: 0.0203
    alpha: -90
    limits: [-225, 45]
    link: {mass: 4.8, com: [-0.0203, -0.0141, 0.070], inertia: [0.066, 0.086, 0.020, 0, 0, 0]}
    motor: {inertia: 200.0e-6, gear_ratio: 53.7063}
    friction: {viscous: 3.9804, coulomb: 6.3642}
  - name: q4
    theta: q
    s: 0.4318
    a: 0
    alpha: 90
    limits: [-110, 170]
    link: {mass: 0.82, com: [0, 0.019, 0], inertia: [1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0]}
    motor: {inertia: 33.0e-6, gear_ratio: 76.0364}
    friction: {viscous: 0.4116, coulomb: 1.0683}
  - name: q5
    theta: q
    s: 0
    a: 0
    alpha: -90
    limits: [-100, 100]
    link: {mass: 0.34, com: [0, 0, 0], inertia: [0.3e-3, 0.4e-3, 0.3e-3, 0, 0, 0]}
    motor: {inertia: 33.0e-6, gear_ratio: 71.923}
    friction: {viscous: 0.4273, coulomb: 0.8544}
  - name: q6
    theta: q
    s: 0
    a: 0
    alpha: 0
    limits: [-266, 266]
    link: {mass: 0.09, com: [0, 0, 0.032], inertia: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0]}
    motor: {inertia: 33.0e-6, gear_ratio: 76.686}
    friction: {viscous: 0.2158, coulomb: 0.5544}
