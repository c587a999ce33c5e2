# The textbook's single-position cell (figs. 16.6–16.8, §16.2.1): the transfer table is fed
# blanks from the input store, the robot takes a blank from the table and loads the lathe
# chuck; the lathe is unloaded by its own catcher (`unloader: catcher`), so the robot only
# loads it and the finished part leaves through the catcher (`output: L`). Lathe: removal
# along Y (§12.2); side gripper, so the entry side is chosen among those loading-zone group
# 60 allows (front +X or top +Z) by the cell's criterion. The robot is a 6R arm, not the
# textbook's three-axis one; the generated net at detail='textbook' is the fig. 16.8 net.
name: single-position lathe cell (fig. 16.6)
description: One robot loading a lathe chuck from a transfer table
units: {length: mm, angle: deg}
robot:
  model: ur5
  tool: {xyz: [0, 0, 120]}
  speed_fraction: 0.8
  acceleration_fraction: 0.6
  posture: [0, -90, 90, -90, -90, 0]
  default_acceleration: 8
grippers:
  - {id: G1, type: side, open_time: 0.4, close_time: 0.4, mass: 1.0}
part: {blank_mass: 2.0, finished_mass: 1.7}
equipment:
  - {id: T, kind: transfer_table, name: transfer table, frame: {xyz: [0, 520, 0], rotation: -90}, point: [0, 0, 320], zone_group: 10}
  - {id: L, kind: machine, machine: lathe, name: lathe, frame: {xyz: [560, 0, 0], rotation: 180}, point: [0, 0, 450],
     zone_group: 60, processing_time: 60, unloader: catcher, device_time: 2}
floor: 0
route: [L]
input: T
output: L
scene: one_gripper
