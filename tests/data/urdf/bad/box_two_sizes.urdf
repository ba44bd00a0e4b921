<?xml version="1.0"?>
<!-- Eugene test corpus: a URDF that must be refused; the defect is on the line the test names. -->
<robot name="bad">
  <link name="a">
    <collision>
      <geometry>
        <box size="0.1 0.2"/>
      </geometry>
    </collision>
  </link>
</robot>
