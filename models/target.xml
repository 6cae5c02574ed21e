<!-- rmpcatch target: a 0.4 m quadcopter (rotor tip to rotor tip across the
     diagonal), one emissive, non-specular colour so that the detector can segment
     it and lighting never shifts its centroid. A mocap body: the sim layer moves it
     along its path; it has no collision (contype = conaffinity = 0). -->
<mujoco model="target">
  <default>
    <default class="target">
      <geom contype="0" conaffinity="0" group="2" material="target_emissive" density="0"/>
    </default>
  </default>
  <asset>
    <!-- Pure magenta, emission 1: rendered colour stays (1, 0, 1) under any light. -->
    <material name="target_emissive" rgba="1 0 1 1" emission="1" specular="0" shininess="0" reflectance="0"/>
  </asset>
  <worldbody>
    <body name="target" mocap="true" pos="3 0 16">
      <geom name="target_hull" type="box" size="0.05 0.05 0.025" class="target"/>
      <geom name="target_arm0" type="capsule" fromto="-0.1061 -0.1061 0 0.1061 0.1061 0" size="0.012" class="target"/>
      <geom name="target_arm1" type="capsule" fromto="-0.1061 0.1061 0 0.1061 -0.1061 0" size="0.012" class="target"/>
      <geom name="target_rotor0" type="cylinder" pos="0.1061 0.1061 0.015" size="0.035 0.004" class="target"/>
      <geom name="target_rotor1" type="cylinder" pos="-0.1061 0.1061 0.015" size="0.035 0.004" class="target"/>
      <geom name="target_rotor2" type="cylinder" pos="-0.1061 -0.1061 0.015" size="0.035 0.004" class="target"/>
      <geom name="target_rotor3" type="cylinder" pos="0.1061 -0.1061 0.015" size="0.035 0.004" class="target"/>
    </body>
  </worldbody>
</mujoco>
