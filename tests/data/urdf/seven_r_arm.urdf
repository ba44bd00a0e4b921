<?xml version="1.0"?>
<!-- A 7R arm of the PR2 geometry (offset shoulder pan, lift and upper-arm
     roll meeting, elbow flex on the roll's line, roll-flex-roll wrist) with
     its own lengths and limits, written for Eugene's tests of the 7R IK. -->
<robot name="seven_r_arm">
  <link name="torso"/>
  <link name="pan"/>
  <link name="lift"/>
  <link name="upper_arm"/>
  <link name="elbow"/>
  <link name="forearm"/>
  <link name="wrist_flex"/>
  <link name="wrist_roll"/>
  <link name="tool"/>
  <joint name="shoulder_pan" type="revolute">
    <parent link="torso"/>
    <child link="pan"/>
    <origin xyz="0.02 -0.2 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2" upper="0.6" velocity="2" effort="30"/>
  </joint>
  <joint name="shoulder_lift" type="revolute">
    <parent link="pan"/>
    <child link="lift"/>
    <origin xyz="0.12 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.55" upper="1.4" velocity="2" effort="30"/>
  </joint>
  <joint name="upper_arm_roll" type="revolute">
    <parent link="lift"/>
    <child link="upper_arm"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.9" upper="0.8" velocity="3" effort="30"/>
  </joint>
  <joint name="elbow_flex" type="revolute">
    <parent link="upper_arm"/>
    <child link="elbow"/>
    <origin xyz="0.38 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3" upper="0" velocity="3" effort="30"/>
  </joint>
  <joint name="forearm_roll" type="continuous">
    <parent link="elbow"/>
    <child link="forearm"/>
    <axis xyz="1 0 0"/>
  </joint>
  <joint name="wrist_flex" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_flex"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.1" upper="0" velocity="3" effort="10"/>
  </joint>
  <joint name="wrist_roll" type="continuous">
    <parent link="wrist_flex"/>
    <child link="wrist_roll"/>
    <axis xyz="1 0 0"/>
  </joint>
  <joint name="tool_frame" type="fixed">
    <parent link="wrist_roll"/>
    <child link="tool"/>
    <origin xyz="0.16 0 0"/>
  </joint>
</robot>
