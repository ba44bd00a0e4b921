<?xml version="1.0"?>
<!-- Eugene test corpus: a URDF that must be refused; the defect is on the line the test names. -->
<robot name="bad">
  <link name="a"/>
  <link name="b"/>
  <joint name="ab" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="ba" type="revolute">
    <parent link="b"/>
    <child link="a"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>
