<robot name="r">
  <link name="a">xá