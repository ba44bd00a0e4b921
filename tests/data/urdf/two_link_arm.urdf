<?xml version="1.0"?>
<!-- A hand-checkable arm: a base, a shoulder turning about Z, an elbow
     turning about Y, a prismatic wrist slide and a gripper finger mimicking the
     slide. Written for Eugene's tests. -->
<robot name="two_link_arm">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <inertial>
      <mass value="4"/>
      <origin xyz="0 0 0.05"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.2"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.1" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
    </collision>
  </link>
  <link name="upper_arm">
    <visual>
      <origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.5"/></geometry>
    </visual>
  </link>
  <link name="forearm">
    <collision><geometry><mesh filename="meshes/tetra.stl" scale="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="hand"><visual><geometry><sphere radius="0.05"/></geometry></visual></link>
  <link name="finger"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="50"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="forearm"/>
    <child link="hand"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.1" velocity="0.5" effort="20"/>
  </joint>
  <joint name="finger_joint" type="prismatic">
    <parent link="hand"/>
    <child link="finger"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.2" velocity="1" effort="5"/>
    <mimic joint="slide" multiplier="2" offset="0.01"/>
  </joint>
</robot>
