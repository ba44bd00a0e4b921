<?xml version="1.0"?>
<!-- Eugene test corpus: a URDF that must be refused; the defect is on the line the test names. -->
<robot name="bad">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="j" type="continuous">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="k" type="fixed">
    <parent link="b"/>
    <child link="c"/>
    <mimic joint="j"/>
  </joint>
</robot>
