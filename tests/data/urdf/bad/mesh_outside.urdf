<?xml version="1.0"?>
<!-- Eugene test corpus: a URDF that must be refused; the defect is on the line the test names. -->
<robot name="bad">
  <link name="a">
    <visual>
      <geometry><mesh filename="/etc/hosts"/></geometry>
    </visual>
  </link>
</robot>
