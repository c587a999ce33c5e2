# Franka Emika Panda (FER), 7 DOF, MODIFIED (Craig, proximal) DH exactly as in Franka's
# documentation ("Robot and interface specifications", DH table): each row holds a and
# alpha of the PREVIOUS axis (a_{i-1}, alpha_{i-1}), then theta_i and d_i.
#   d1 = 0.333, d3 = 0.316, a4 = 0.0825, a5 = -0.0825, d5 = 0.384, a7 = 0.088 m;
#   flange: d = 0.107 m (written as the tool transform). The Franka Hand would add
#   Tz(0.1034)·Rz(-45°) on top of the flange; it is NOT included.
# Limits (rad, rad/s, rad/s^2, N·m): Franka documentation / libfranka limits:
#   q_min/q_max, dq_max = 2.175 (1-4), 2.61 (5-7), ddq_max = 15, 7.5, 10, 12.5, 15, 20, 20,
#   tau_max = 87 (1-4), 12 (5-7).
# Inertial data: franka_description's published <inertial> elements for link1..link7
# (franka_ros), attributed to the identification of C. Gaz, M. Cognetti, A. Oliva,
# P. Robuffo Giordano, A. De Luca, "Dynamic identification of the Franka Emika Panda robot
# with retrieval of feasible parameters using penalty-based optimization", IEEE RA-L 4(4),
# 2019. Frames: Franka's link frames coincide with these modified-DH frames. Inertia order
# here is [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] about the COM. APPROXIMATE: the link-1 values in
# particular are known to be odd (Ixx ≈ Iyy ≈ 0.70 kg·m^2).
# Units: metres and RADIANS (Franka's own numbers); 1.5707963267948966 = pi/2.
name: panda
description: Franka Emika Panda, 7-DOF, modified DH (Franka's table)
source: >-
  Franka Emika, Robot and interface specifications (modified DH table, joint position,
  velocity, acceleration and torque limits); inertial data from franka_description
  (franka_ros), after Gaz et al., IEEE RA-L 4(4) 2019 - approximate.
convention: modified
units: {length: m, angle: rad}
gravity: [0, 0, -9.81]
tool: {xyz: [0, 0, 0.107], rpy: [0, 0, 0]}
# Named configuration: RTB Panda's qr (ready). RTB's qz (all zeros) is left out: joint 4's
# range [-3.0718, -0.0698] rad excludes 0.
configs:
  qr: [0, -0.3, 0, -2.2, 0, 2.0, 0.7853981633974483]
joints:
  - name: joint1
    a: 0
    alpha: 0
    theta: q
    s: 0.333
    limits: [-2.8973, 2.8973]
    velocity_limit: 2.175
    acceleration_limit: 15
    effort_limit: 87
    link: {mass: 4.970684, com: [0.003875, 0.002081, -0.04762], inertia: [0.70337, 0.70661, 0.009117, -0.000139, 0.019169, 0.006772]}
  - name: joint2
    a: 0
    alpha: -1.5707963267948966
    theta: q
    s: 0
    limits: [-1.7628, 1.7628]
    velocity_limit: 2.175
    acceleration_limit: 7.5
    effort_limit: 87
    link: {mass: 0.646926, com: [-0.003141, -0.02872, 0.003495], inertia: [0.007962, 0.02811, 0.025995, -0.003925, 0.000704, 0.010254]}
  - name: joint3
    a: 0
    alpha: 1.5707963267948966
    theta: q
    s: 0.316
    limits: [-2.8973, 2.8973]
    velocity_limit: 2.175
    acceleration_limit: 10
    effort_limit: 87
    link: {mass: 3.228604, com: [0.027518, 0.039252, -0.066502], inertia: [0.037242, 0.036155, 0.01083, -0.004761, -0.012805, -0.011396]}
  - name: joint4
    a: 0.0825
    alpha: 1.5707963267948966
    theta: q
    s: 0
    limits: [-3.0718, -0.0698]
    velocity_limit: 2.175
    acceleration_limit: 12.5
    effort_limit: 87
    link: {mass: 3.587895, com: [-0.05317, 0.104419, 0.027454], inertia: [0.025853, 0.019552, 0.028323, 0.007796, 0.008641, -0.001332]}
  - name: joint5
    a: -0.0825
    alpha: -1.5707963267948966
    theta: q
    s: 0.384
    limits: [-2.8973, 2.8973]
    velocity_limit: 2.61
    acceleration_limit: 15
    effort_limit: 12
    link: {mass: 1.225946, com: [-0.011953, 0.041065, -0.038437], inertia: [0.035549, 0.029474, 0.008627, -0.002117, 0.000229, -0.004037]}
  - name: joint6
    a: 0
    alpha: 1.5707963267948966
    theta: q
    s: 0
    limits: [-0.0175, 3.7525]
    velocity_limit: 2.61
    acceleration_limit: 20
    effort_limit: 12
    link: {mass: 1.666555, com: [0.060149, -0.014117, -0.010517], inertia: [0.001964, 0.004354, 0.005433, 0.000109, 0.000341, -0.001158]}
  - name: joint7
    a: 0.088
    alpha: 1.5707963267948966
    theta: q
    s: 0
    limits: [-2.8973, 2.8973]
    velocity_limit: 2.61
    acceleration_limit: 20
    effort_limit: 12
    link: {mass: 0.735522, com: [0.010517, -0.004252, 0.061597], inertia: [0.012516, 0.010027, 0.004815, -0.000428, -0.000741, -0.001196]}
