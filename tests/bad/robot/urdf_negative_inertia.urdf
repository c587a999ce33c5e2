<?xml version="1.0"?>
<!-- Link l1's inertia has a negative principal moment: no mass distribution has it. -->
<robot name="negative_inertia">
  <link name="base"/>
  <link name="l1">
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="-0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
</robot>
