<mujoco model="door_cabinet">
  <!-- Scene convention: world origin at the centre of the table top, +z up, the robot at -x
       facing +x. Articulated parts are bodies with slide or hinge joints; free bodies
       (freejoint) are movable objects. The body named "table" is the support surface. -->
  <compiler angle="radian"/>
  <option timestep="0.002"/>
  <default>
    <default class="wood"><geom type="box" rgba="0.55 0.38 0.22 1" density="400"/></default>
    <default class="metal"><geom rgba="0.7 0.7 0.75 1" density="2000"/></default>
    <default class="stripe"><geom type="box" size="0.0015 0.004 0.038" contype="0" conaffinity="0" density="0" group="1"/></default>
  </default>
  <worldbody>
    <light name="top_light" pos="0 0 2" dir="0 0 -1"/>
    <body name="table">
      <geom name="table_top" type="box" size="0.4 0.4 0.025" pos="0 0 -0.025" rgba="0.8 0.8 0.8 1"/>
    </body>
    <body name="cabinet" pos="0.11 0 0">
      <!-- open-top cabinet: the cups are taken out from above once the door is open -->
      <geom class="wood" name="cabinet_bottom" size="0.12 0.2 0.01" pos="0 0 0.01"/>
      <geom class="wood" name="cabinet_left" size="0.12 0.01 0.1" pos="0 0.19 0.12"/>
      <geom class="wood" name="cabinet_right" size="0.12 0.01 0.1" pos="0 -0.19 0.12"/>
      <geom class="wood" name="cabinet_back" size="0.01 0.18 0.1" pos="0.11 0 0.12"/>
      <body name="door" pos="-0.128 0.19 0.12">
        <joint name="door_hinge" type="hinge" axis="0 0 1" range="-1.6 0" damping="0.5" frictionloss="0.05"/>
        <geom class="wood" name="door_panel" size="0.006 0.188 0.098" pos="0 -0.19 0" rgba="0.65 0.48 0.3 1"/>
        <body name="door_handle" pos="-0.1 -0.29 0.06">
          <geom class="metal" name="door_handle_bar" type="capsule" size="0.008" fromto="0 -0.07 0 0 0.07 0"/>
          <geom class="metal" name="door_handle_post_l" type="box" size="0.047 0.006 0.006" pos="0.047 0.06 0"/>
          <geom class="metal" name="door_handle_post_r" type="box" size="0.047 0.006 0.006" pos="0.047 -0.06 0"/>
        </body>
      </body>
    </body>
    <body name="cup_1" pos="0.12 -0.1 0.0605">
      <freejoint name="cup_1_free"/>
      <geom name="cup_1_shell" type="cylinder" size="0.03 0.04" mass="0.12" rgba="0.92 0.92 0.9 1" friction="1.5 0.01 0.001" condim="4"/>
      <geom class="stripe" name="cup_1_stripe0" pos="0.0305 0.0000 0" quat="1.00000 0 0 0.00000" rgba="0.15 0.3 0.8 1"/>
      <geom class="stripe" name="cup_1_stripe1" pos="0.0153 0.0264 0" quat="0.86603 0 0 0.50000" rgba="0.15 0.3 0.8 1"/>
      <geom class="stripe" name="cup_1_stripe2" pos="-0.0152 0.0264 0" quat="0.50000 0 0 0.86603" rgba="0.15 0.3 0.8 1"/>
      <geom class="stripe" name="cup_1_stripe3" pos="-0.0305 0.0000 0" quat="0.00000 0 0 1.00000" rgba="0.15 0.3 0.8 1"/>
      <geom class="stripe" name="cup_1_stripe4" pos="-0.0153 -0.0264 0" quat="-0.50000 0 0 0.86603" rgba="0.15 0.3 0.8 1"/>
      <geom class="stripe" name="cup_1_stripe5" pos="0.0153 -0.0264 0" quat="-0.86603 0 0 0.50000" rgba="0.15 0.3 0.8 1"/>
    </body>
    <body name="cup_2" pos="0.12 0.0 0.0605">
      <freejoint name="cup_2_free"/>
      <geom name="cup_2_shell" type="cylinder" size="0.03 0.04" mass="0.12" rgba="0.92 0.92 0.9 1" friction="1.5 0.01 0.001" condim="4"/>
      <geom class="stripe" name="cup_2_stripe0" pos="0.0305 0.0000 0" quat="1.00000 0 0 0.00000" rgba="0.8 0.2 0.15 1"/>
      <geom class="stripe" name="cup_2_stripe1" pos="0.0153 0.0264 0" quat="0.86603 0 0 0.50000" rgba="0.8 0.2 0.15 1"/>
      <geom class="stripe" name="cup_2_stripe2" pos="-0.0152 0.0264 0" quat="0.50000 0 0 0.86603" rgba="0.8 0.2 0.15 1"/>
      <geom class="stripe" name="cup_2_stripe3" pos="-0.0305 0.0000 0" quat="0.00000 0 0 1.00000" rgba="0.8 0.2 0.15 1"/>
      <geom class="stripe" name="cup_2_stripe4" pos="-0.0153 -0.0264 0" quat="-0.50000 0 0 0.86603" rgba="0.8 0.2 0.15 1"/>
      <geom class="stripe" name="cup_2_stripe5" pos="0.0153 -0.0264 0" quat="-0.86603 0 0 0.50000" rgba="0.8 0.2 0.15 1"/>
    </body>
    <body name="cup_3" pos="0.12 0.1 0.0605">
      <freejoint name="cup_3_free"/>
      <geom name="cup_3_shell" type="cylinder" size="0.03 0.04" mass="0.12" rgba="0.92 0.92 0.9 1" friction="1.5 0.01 0.001" condim="4"/>
      <geom class="stripe" name="cup_3_stripe0" pos="0.0305 0.0000 0" quat="1.00000 0 0 0.00000" rgba="0.2 0.6 0.2 1"/>
      <geom class="stripe" name="cup_3_stripe1" pos="0.0153 0.0264 0" quat="0.86603 0 0 0.50000" rgba="0.2 0.6 0.2 1"/>
      <geom class="stripe" name="cup_3_stripe2" pos="-0.0152 0.0264 0" quat="0.50000 0 0 0.86603" rgba="0.2 0.6 0.2 1"/>
      <geom class="stripe" name="cup_3_stripe3" pos="-0.0305 0.0000 0" quat="0.00000 0 0 1.00000" rgba="0.2 0.6 0.2 1"/>
      <geom class="stripe" name="cup_3_stripe4" pos="-0.0153 -0.0264 0" quat="-0.50000 0 0 0.86603" rgba="0.2 0.6 0.2 1"/>
      <geom class="stripe" name="cup_3_stripe5" pos="0.0153 -0.0264 0" quat="-0.86603 0 0 0.50000" rgba="0.2 0.6 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
