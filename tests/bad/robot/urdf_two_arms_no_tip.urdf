<?xml version="1.0"?>
<!-- Two equally long arms on link "base" and no tip= to say which one is meant. -->
<robot name="branching">
  <link name="base"/>
  <link name="arm_a"/>
  <link name="arm_b"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm_a"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="base"/>
    <child link="arm_b"/>
    <origin xyz="0.2 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
</robot>
