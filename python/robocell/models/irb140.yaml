# ABB IRB 140 (6 kg, 0.81 m reach): 6R industrial arm with a spherical wrist, standard DH.
# DH lengths (d1 = 0.352, a1 = 0.070, a2 = 0.360, d4 = 0.380, d6 = 0.065 m) and link
# twists (-90, 0, -90, 90, -90, 0 deg): P. Corke, Robotics Toolbox for Python, model
# `IRB140` (roboticstoolbox/models/DH/IRB140.py), which cites the ABB IRB 140 data sheet
# and A. Djuric & R. J. Urbanic; the lengths match the data-sheet dimension drawing.
# Offsets: theta2 = q2 - 90° so that q = 0 is ABB's calibration (home) pose — upper arm
# vertical, forearm horizontal pointing along x0, wrist straight — and the joint
# variables are ABB's axis angles with ABB's positive directions for axes 1-3 (axis 2
# positive tilts the upper arm forward, axis 3 positive tilts the forearm down). At
# q = 0 the flange centre is at (0.070 + 0.380 + 0.065, 0, 0.352 + 0.360) m.
# Working ranges and maximum axis speeds: ABB IRB 140 data sheet / product specification:
#   axis 1 ±180°, 2 -90..+110°, 3 -230..+50°, 4 ±200°, 5 ±115°, 6 ±400°;
#   200, 200, 260, 360, 360, 450 °/s.
#   (Quoted from the data sheet as remembered; could not be re-checked against a copy.
#   RTB uses ±120° for axis 5.) The signs of axes 4-6 relative to ABB's are not
#   asserted (their ranges are symmetric).
# Inertial data: ABB publishes none. (RTB's IRB140 carries link-1..3 values from the
# ARTE toolbox with evident unit errors in the COMs; they are not copied.)
name: irb140
description: ABB IRB 140, 6R industrial arm with spherical wrist (standard DH)
source: >-
  Kinematics: P. Corke, Robotics Toolbox for Python, model IRB140 (after the ABB IRB 140
  data sheet and Djuric & Urbanic); offsets chosen so q = ABB axis angles. Ranges and
  speeds: ABB IRB 140 data sheet (from memory, unverified). No inertial data (not published).
convention: standard
units: {length: m, angle: deg}
gravity: [0, 0, -9.81]
# Named configurations. q2 here = RTB IRB140's q2 + 90°, so RTB's qz (all zeros) is
# [0, 90, 0, 0, 0, 0] here; `home` is ABB's calibration pose q = 0. RTB's qr
# [0, -90, 90, 0, 90, -90] is left out: its q3 = +90° is outside axis 3's range [-230, 50].
configs:
  qz: [0, 90, 0, 0, 0, 0]
  home: [0, 0, 0, 0, 0, 0]
joints:
  - {name: axis1, theta: q, s: 0.352, a: 0.070, alpha: -90, limits: [-180, 180], velocity_limit: 200}
  - {name: axis2, theta: q, offset: -90, s: 0, a: 0.360, alpha: 0, limits: [-90, 110], velocity_limit: 200}
  - {name: axis3, theta: q, s: 0, a: 0, alpha: -90, limits: [-230, 50], velocity_limit: 260}
  - {name: axis4, theta: q, s: 0.380, a: 0, alpha: 90, limits: [-200, 200], velocity_limit: 360}
  - {name: axis5, theta: q, s: 0, a: 0, alpha: -90, limits: [-115, 115], velocity_limit: 360}
  - {name: axis6, theta: q, s: 0.065, a: 0, alpha: 0, limits: [-400, 400], velocity_limit: 450}
