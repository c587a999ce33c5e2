# Stanford arm (Scheinman), R-R-P-R-R-R, standard DH.
# Kinematic parameters, joint ranges, masses, inertias and reflected armature inertias:
# P. Corke, Robotics Toolbox for Python, model `Stanford`
# (roboticstoolbox/models/DH/Stanford.py), which cites Stanford AIM-177 fig. 2.3
# (kinematics), R. P. Paul, "Robot Manipulators", 1981, tables 6.5/6.6 (dynamics) and
# Dobrotin & Scheinman, IJCAI 1973.
# Gear ratios are unknown; RTB gives the REFLECTED armature inertia with gear ratio 1,
# copied here as motor {inertia, gear_ratio: 1}.
# CORRECTION (uncertain): RTB lists the centres of mass of links 2..6 as
#   [0,-1.054,0], [0,0,-6.447], [0,0.092,-0.054], [0,0.566,0.003], [0,0,1.554] m,
# which is physically impossible for an arm this size (a COM 1 m off the shoulder axis,
# 6.4 m along the boom). They look like decimetres (link 1's [0, 0.0175, -0.1105] is in
# metres). Here they are divided by 10. RTB's inertia values are copied unchanged; it is
# not certain whether Paul gives them about the COM or about the link origin. Link 5's
# RTB inertia [0.003, 0.0004, 0] violates the triangle inequality of principal moments;
# CHANGED here to [0.003, 0.0004, 0.0026] (Izz raised to the smallest realisable value).
# Treat the Stanford dynamics as approximate.
name: stanford
description: Stanford arm (RRPRRR), Paul / Scheinman parameters
source: >-
  P. Corke, Robotics Toolbox for Python, model Stanford (kinematics from Stanford
  AIM-177 fig. 2.3; dynamics from R. P. Paul, Robot Manipulators, MIT Press 1981,
  tables 6.5, 6.6). COMs of links 2-6 divided by 10 (suspected unit error in RTB).
convention: standard
units: {length: m, angle: deg}
gravity: [0, 0, -9.81]
# No named configurations: RTB Stanford's qz and qr (all zeros) put the prismatic joint 3
# at 0 m, outside its stroke [0.3048, 1.27] m.
joints:
  - name: q1
    theta: q
    s: 0.412
    a: 0
    alpha: -90
    limits: [-170, 170]
    link: {mass: 9.29, com: [0, 0.0175, -0.1105], inertia: [0.276, 0.255, 0.071, 0, 0, 0]}
    motor: {inertia: 0.953, gear_ratio: 1}
  - name: q2
    theta: q
    s: 0.154
    a: 0
    alpha: 90
    limits: [-170, 170]
    link: {mass: 5.01, com: [0, -0.1054, 0], inertia: [0.108, 0.018, 0.100, 0, 0, 0]}
    motor: {inertia: 2.193, gear_ratio: 1}
  - name: q3
    theta: -90
    s: q
    a: 0.0203
    alpha: 0
    limits: [0.3048, 1.27]      # 12 in .. 50 in
    link: {mass: 4.25, com: [0, 0, -0.6447], inertia: [2.51, 2.51, 0.006, 0, 0, 0]}
    motor: {inertia: 0.782, gear_ratio: 1}
  - name: q4
    theta: q
    s: 0
    a: 0
    alpha: -90
    limits: [-170, 170]
    link: {mass: 1.08, com: [0, 0.0092, -0.0054], inertia: [0.002, 0.001, 0.001, 0, 0, 0]}
    motor: {inertia: 0.106, gear_ratio: 1}
  - name: q5
    theta: q
    s: 0
    a: 0
    alpha: 90
    limits: [-90, 90]
    link: {mass: 0.630, com: [0, 0.0566, 0.0003], inertia: [0.003, 0.0004, 0.0026, 0, 0, 0]}
    motor: {inertia: 0.097, gear_ratio: 1}
  - name: q6
    theta: q
    s: 0
    a: 0
    alpha: 0
    limits: [-170, 170]
    link: {mass: 0.51, com: [0, 0, 0.1554], inertia: [0.013, 0.013, 0.0003, 0, 0, 0]}
    motor: {inertia: 0.020, gear_ratio: 1}
