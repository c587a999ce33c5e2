<?xml version="1.0"?>
<!-- A floating root: the arm's base moves freely in the world (a 6-DOF joint), so the
     chain from the root is not a fixed-base serial chain. -->
<robot name="floating">
  <link name="world"/>
  <link name="base"/>
  <link name="link1"/>
  <joint name="free" type="floating">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
</robot>
