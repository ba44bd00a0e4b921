<?xml version="1.0"?>
<!-- Eugene test corpus: a URDF that must be refused; the defect is on the line the test names. -->
<robot name="bad">
  <link name="root"/>
  <link name="a"/>
  <joint name="ra" type="revolute">
    <parent link="root"/>
    <child link="a"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="c"/>
  <link name="d"/>
  <joint name="cd" type="revolute">
    <parent link="c"/>
    <child link="d"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="dc" type="revolute">
    <parent link="d"/>
    <child link="c"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>
