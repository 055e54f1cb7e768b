<mujoco model="one_cup">
  <!-- A scene written for the tests only: one cup on a bare table. -->
  <compiler angle="radian"/>
  <worldbody>
    <body name="table">
      <geom name="table_top" type="box" size="0.4 0.4 0.025" pos="0 0 -0.025"/>
    </body>
    <body name="cup_1" pos="0.0 -0.1 0.0405">
      <freejoint name="cup_1_free"/>
      <geom name="cup_1_shell" type="cylinder" size="0.03 0.04" mass="0.12" friction="1.5 0.01 0.001" condim="4"/>
    </body>
  </worldbody>
</mujoco>
