<mujoco model="two_cups">
  <!-- A scene written for the tests only: two cups on a bare table (no articulated object). -->
  <compiler angle="radian"/>
  <worldbody>
    <body name="table">
      <geom name="table_top" type="box" size="0.4 0.4 0.025" pos="0 0 -0.025"/>
    </body>
    <body name="mug_a" pos="0.0 -0.12 0.0405">
      <freejoint name="mug_a_free"/>
      <geom name="mug_a_shell" type="cylinder" size="0.03 0.04" mass="0.12" friction="1.5 0.01 0.001" condim="4"/>
    </body>
    <body name="mug_b" pos="0.0 0.12 0.0405">
      <freejoint name="mug_b_free"/>
      <geom name="mug_b_shell" type="cylinder" size="0.03 0.04" mass="0.12" friction="1.5 0.01 0.001" condim="4"/>
    </body>
  </worldbody>
</mujoco>
