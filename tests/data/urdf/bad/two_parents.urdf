<?xml version="1.0"?>
<!-- Eugene test corpus: a URDF that must be refused; the defect is on the line the test names. -->
<robot name="bad">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="ac" type="revolute">
    <parent link="a"/>
    <child link="c"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="bc" type="revolute">
    <parent link="b"/>
    <child link="c"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>
