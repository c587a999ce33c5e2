# R-P-R arm of the textbook's fig. 5.2 (kinematic pair table of §5.1).
# Kinematics: exactly that table; its fixed lengths a2*, a3* (symbolic in the textbook)
# are taken as a2* = 250 mm, a3* = 150 mm. Joint limits: chosen for this example.
# Velocity/acceleration/effort limits and all inertial data are ILLUSTRATIVE (the
# textbook gives none): slender-rod links of plausible mass.
name: textbook_rpr
description: R-P-R arm of fig. 5.2 (textbook table of kinematic pairs, §5.1)
source: >-
  Textbook (Russian robotics lecture course), lecture 5, fig. 5.2 and its table of
  kinematic pairs; a2 = 250 mm, a3 = 150 mm chosen here (the textbook leaves
  a2*, a3* symbolic).
  Inertial data and rate/effort limits are illustrative, not from the textbook.
convention: standard
units: {length: mm, angle: deg}
gravity: [0, 0, -9.81]
joints:
  - name: q1
    theta: q
    s: 0
    a: 0
    alpha: 0
    limits: [-170, 170]
    velocity_limit: 90          # deg/s (illustrative)
    acceleration_limit: 180     # deg/s^2 (illustrative)
    effort_limit: 60            # N·m (illustrative)
    link:                       # column, rotates about z0; frame 1 is on its axis
      mass: 10.0
      com: [0, 0, -150]         # mm
      inertia: [0.08, 0.08, 0.02, 0, 0, 0]   # kg·m^2 about the COM
  - name: q2
    theta: 180
    s: q
    a: 250
    alpha: 90
    limits: [100, 600]
    velocity_limit: 500         # mm/s (illustrative)
    acceleration_limit: 1000    # mm/s^2 (illustrative)
    effort_limit: 300           # N (illustrative)
    link:                       # arm of length a2 along x2; frame 2 at its far end
      mass: 4.0
      com: [-125, 0, 0]         # mm
      inertia: [0.002, 0.021, 0.021, 0, 0, 0]
  - name: q3
    theta: q
    s: 0
    a: 150
    alpha: -90
    limits: [-120, 120]
    velocity_limit: 120         # deg/s (illustrative)
    acceleration_limit: 360     # deg/s^2 (illustrative)
    effort_limit: 20            # N·m (illustrative)
    link:                       # gripper link of length a3 along x3
      mass: 2.0
      com: [-75, 0, 0]          # mm
      inertia: [0.0005, 0.004, 0.004, 0, 0, 0]
