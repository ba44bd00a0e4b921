<?xml version="1.0"?>
<!-- A 6R arm of the Universal Robots geometry (joints 2-4 parallel, 4 and 5
     meeting, 5 and 6 meeting) with its own lengths, one axis reversed and a
     turned base, written for Eugene's tests of the closed-form 6R IK. -->
<robot name="six_r_arm">
  <link name="world"/>
  <link name="base"/>
  <link name="shoulder"/>
  <link name="upper_arm"/>
  <link name="forearm"/>
  <link name="wrist_1"/>
  <link name="wrist_2"/>
  <link name="wrist_3"/>
  <link name="tool"/>
  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0.2 -0.1 0.05" rpy="0 0 0.6"/>
  </joint>
  <joint name="pan" type="revolute">
    <parent link="base"/>
    <child link="shoulder"/>
    <origin xyz="0 0 0.128"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="2.1" effort="330"/>
  </joint>
  <joint name="lift" type="revolute">
    <parent link="shoulder"/>
    <child link="upper_arm"/>
    <origin xyz="0 0.176 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="2.1" effort="330"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 -0.128 0.612"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.1" effort="150"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_1"/>
    <origin xyz="0 0 0.572" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.1" effort="56"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1"/>
    <child link="wrist_2"/>
    <origin xyz="0 0.116 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.1" effort="56"/>
  </joint>
  <joint name="wrist_3_joint" type="continuous">
    <parent link="wrist_2"/>
    <child link="wrist_3"/>
    <origin xyz="0 0 0.116"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="wrist_3"/>
    <child link="tool"/>
    <origin xyz="0 0.092 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
</robot>
