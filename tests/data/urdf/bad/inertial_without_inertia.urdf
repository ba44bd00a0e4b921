<?xml version="1.0"?>
<!-- Eugene test corpus: a URDF that must be refused; the defect is on the line the test names. -->
<robot name="bad">
  <link name="a">
    <inertial>
      <mass value="2"/>
    </inertial>
  </link>
</robot>
