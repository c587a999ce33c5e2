name: gripper change (unknown stage)
robot: {model: ur5}
grippers:
  - {id: G1, handles: [blank, TO9]}
  - {id: G2, handles: [TO1, TO2]}
tool_changer: {station: TS, change_time: 3}
equipment:
  - {id: H1, kind: input_store, frame: {xyz: [0, 520, 0]}, point: [0, 0, 300]}
  - {id: TO1, kind: machine, frame: {xyz: [560, 0, 0], rotation: 180}, point: [0, 0, 420]}
  - {id: TO2, kind: machine, frame: {xyz: [0, -540, 0], rotation: 90}, point: [0, 0, 420]}
  - {id: H2, kind: output_store, frame: {xyz: [-360, 360, 0]}, point: [0, 0, 250]}
  - {id: TS, kind: tool_stand, frame: {xyz: [-420, -300, 0]}, point: [0, 0, 300]}
route: [TO1, TO2]
input: H1
output: H2
scene: one_gripper
