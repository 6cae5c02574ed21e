<!-- Mountain scene: a height field (filled at load time from the scene configuration) on a ground plane. -->
<mujoco model="rmpcatch_mountain">
  <compiler angle="degree" inertiafromgeom="false"/>
  <option timestep="0.002" gravity="0 0 -9.81" integrator="Euler"/>
  <!-- extent keeps znear at 0.1 m whatever the scene size (NOTES: a large plane
       inflates stat.extent). offwidth/offheight are raised at load time to the
       largest render size the configuration asks for. -->
  <statistic extent="10" center="0 0 5"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0" offsamples="0"/>
    <map znear="0.01" zfar="60"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.1 0.2 0.4" width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.32 0.42 0.28" rgb2="0.26 0.36 0.22" width="512" height="512"/>
    <material name="ground" texture="grid" texrepeat="40 40" reflectance="0"/>
    <!-- nrow, ncol and size (radius_x radius_y peak_height base) are replaced at load
         time from scene.terrain; the heights themselves are generated then too. -->
    <hfield name="terrain" nrow="121" ncol="121" size="60 60 8 0.5"/>
    <texture name="rock" type="2d" builtin="checker" rgb1="0.45 0.38 0.3" rgb2="0.4 0.33 0.26" width="512" height="512"/>
    <material name="rock" texture="rock" texrepeat="30 30" reflectance="0"/>
  </asset>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 50" dir="0.3 0.2 -1" diffuse="0.6 0.6 0.6" castshadow="false"/>
    <!-- Terrain: group 0, contype 0 / conaffinity 1 (touched by the carrier only). -->
    <geom name="ground" type="plane" size="200 200 0.1" material="ground" contype="0" conaffinity="1" group="0"/>
    <geom name="terrain" type="hfield" hfield="terrain" pos="0 0 0" material="rock" contype="0" conaffinity="1" group="0"/>
  </worldbody>
  <include file="hexacopter.xml"/>
  <include file="target.xml"/>
</mujoco>
