<?xml version="1.0"?>
<!-- A two-joint arm as vendors ship them: a pedestal and a camera on the base, a sensor on
     link 1, a flange and TCP, a cover and a two-finger hand (one finger mimics the other)
     on link 2. docs/robot-file.md, URDF import. -->
<robot name="gripper_arm">
  <link name="base"/>
  <link name="pedestal"><inertial><mass value="50"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="camera"><inertial><mass value="0.3"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="l1"><inertial><origin xyz="0 0 0.1"/><mass value="3"/>
    <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial></link>
  <link name="sensor"><inertial><mass value="0.2"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.1 0 0"/><mass value="2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>
  <link name="flange"/>
  <link name="tcp"/>
  <link name="cover"><inertial><mass value="1"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="hand"><inertial><mass value="0.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/></inertial></link>
  <link name="fa"><inertial><mass value="0.1"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="fb"><inertial><mass value="0.1"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="pedestal" type="fixed"><parent link="base"/><child link="pedestal"/></joint>
  <joint name="camera_joint" type="revolute"><parent link="base"/><child link="camera"/>
    <origin xyz="0.5 0 1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="50" velocity="2"/></joint>
  <joint name="sensor" type="fixed"><parent link="l1"/><child link="sensor"/>
    <origin xyz="0 0.1 0"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.2"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="50" velocity="2"/></joint>
  <joint name="flange" type="fixed"><parent link="l2"/><child link="flange"/>
    <origin xyz="0.4 0 0"/></joint>
  <joint name="tcp_joint" type="fixed"><parent link="flange"/><child link="tcp"/>
    <origin xyz="0 0 0.05"/></joint>
  <joint name="cover" type="fixed"><parent link="l2"/><child link="cover"/>
    <origin xyz="0 0.2 0"/></joint>
  <joint name="hand_joint" type="fixed"><parent link="l2"/><child link="hand"/>
    <origin xyz="0.3 0 0" rpy="0 0 1.5707963267948966"/></joint>
  <joint name="finger_a" type="prismatic"><parent link="hand"/><child link="fa"/>
    <origin xyz="0 0.05 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="0.1"/></joint>
  <joint name="finger_b" type="prismatic"><parent link="hand"/><child link="fb"/>
    <origin xyz="0 -0.05 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="10" velocity="0.1"/>
    <mimic joint="finger_a"/></joint>
</robot>
