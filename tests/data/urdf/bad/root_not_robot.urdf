<?xml version="1.0"?>
<!-- Eugene test corpus: a URDF that must be refused; the defect is on the line the test names. -->
<model name="m">
  <link name="a"/>
</model>
