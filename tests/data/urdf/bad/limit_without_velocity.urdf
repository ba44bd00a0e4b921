<?xml version="1.0"?>
<!-- Eugene test corpus: a URDF that must be refused; the defect is on the line the test names. -->
<robot name="bad">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <limit lower="-1" upper="1" effort="5"/>
  </joint>
</robot>
