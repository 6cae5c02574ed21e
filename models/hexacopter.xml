<!-- rmpcatch carrier: a firefly-class hexacopter (RotorS "firefly" values, see
     ../shared/NOTES-mujoco-osmesa.md). The sim layer reads mass, inertia and the
     rotor layout from this model, so this file is the one source of truth.
     Include it inside <worldbody> of a scene via the scene files. -->
<mujoco model="hexacopter">
  <default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1" density="0"/>
    </default>
    <default class="collision">
      <!-- Carrier collision geoms: contype 1 touches terrain (conaffinity 1), never the target. -->
      <geom contype="1" conaffinity="0" group="3" density="0" rgba="1 0 0 0.3"/>
    </default>
  </default>
  <asset>
    <material name="frame" rgba="0.15 0.15 0.17 1" specular="0.3"/>
    <material name="body_shell" rgba="0.85 0.45 0.1 1" specular="0.4"/>
    <material name="prop_ccw" rgba="0.2 0.2 0.9 0.55"/>
    <material name="prop_cw" rgba="0.9 0.9 0.9 0.55"/>
    <material name="net_rim" rgba="0.95 0.95 0.2 1"/>
  </asset>
  <worldbody>
    <body name="carrier" pos="0 0 10">
      <freejoint name="carrier_free"/>
      <!-- 1.5 kg frame + 6 x 5 g rotors; inertia of the RotorS firefly, except Izz:
           RotorS's 0.0977 violates the triangle inequality (Ixx + Iyy = 0.0806 < Izz),
           which MuJoCo rejects, so Izz is set to the largest physical value, 0.0806. -->
      <inertial pos="0 0 0" mass="1.53" diaginertia="0.0347563 0.0458929 0.0806"/>
      <!-- The upward camera is the body frame (SPEC): image columns along body +x,
           rows along body +y, looking along body +z. fovy is overwritten at load
           time from the camera intrinsics in the configuration. -->
      <camera name="up_camera" pos="0 0 0" xyaxes="1 0 0 0 -1 0" fovy="67.9351"/>
      <geom name="hull" type="ellipsoid" size="0.09 0.09 0.035" pos="0 0 -0.01" material="body_shell" class="visual"/>
      <geom name="battery" type="box" size="0.06 0.03 0.02" pos="0 0 -0.06" material="frame" class="visual"/>
      <geom name="arm0" type="capsule" fromto="0 0 0 0.18620 0.10750 0" size="0.008" material="frame" class="visual"/>
      <geom name="arm1" type="capsule" fromto="0 0 0 0.00000 0.21500 0" size="0.008" material="frame" class="visual"/>
      <geom name="arm2" type="capsule" fromto="0 0 0 -0.18620 0.10750 0" size="0.008" material="frame" class="visual"/>
      <geom name="arm3" type="capsule" fromto="0 0 0 -0.18620 -0.10750 0" size="0.008" material="frame" class="visual"/>
      <geom name="arm4" type="capsule" fromto="0 0 0 -0.00000 -0.21500 0" size="0.008" material="frame" class="visual"/>
      <geom name="arm5" type="capsule" fromto="0 0 0 0.18620 -0.10750 0" size="0.008" material="frame" class="visual"/>
      <geom name="prop0" type="cylinder" pos="0.18620 0.10750 0.03" size="0.1 0.003" material="prop_ccw" class="visual"/>
      <geom name="motor0" type="cylinder" pos="0.18620 0.10750 0.012" size="0.014 0.012" material="frame" class="visual"/>
      <geom name="prop1" type="cylinder" pos="0.00000 0.21500 0.03" size="0.1 0.003" material="prop_cw" class="visual"/>
      <geom name="motor1" type="cylinder" pos="0.00000 0.21500 0.012" size="0.014 0.012" material="frame" class="visual"/>
      <geom name="prop2" type="cylinder" pos="-0.18620 0.10750 0.03" size="0.1 0.003" material="prop_ccw" class="visual"/>
      <geom name="motor2" type="cylinder" pos="-0.18620 0.10750 0.012" size="0.014 0.012" material="frame" class="visual"/>
      <geom name="prop3" type="cylinder" pos="-0.18620 -0.10750 0.03" size="0.1 0.003" material="prop_cw" class="visual"/>
      <geom name="motor3" type="cylinder" pos="-0.18620 -0.10750 0.012" size="0.014 0.012" material="frame" class="visual"/>
      <geom name="prop4" type="cylinder" pos="-0.00000 -0.21500 0.03" size="0.1 0.003" material="prop_ccw" class="visual"/>
      <geom name="motor4" type="cylinder" pos="-0.00000 -0.21500 0.012" size="0.014 0.012" material="frame" class="visual"/>
      <geom name="prop5" type="cylinder" pos="0.18620 -0.10750 0.03" size="0.1 0.003" material="prop_cw" class="visual"/>
      <geom name="motor5" type="cylinder" pos="0.18620 -0.10750 0.012" size="0.014 0.012" material="frame" class="visual"/>
      <geom name="leg0" type="capsule" fromto="0.06 0.06 -0.03 0.09 0.09 -0.16" size="0.006" material="frame" class="visual"/>
      <geom name="leg1" type="capsule" fromto="-0.06 0.06 -0.03 -0.09 0.09 -0.16" size="0.006" material="frame" class="visual"/>
      <geom name="leg2" type="capsule" fromto="-0.06 -0.06 -0.03 -0.09 -0.09 -0.16" size="0.006" material="frame" class="visual"/>
      <geom name="leg3" type="capsule" fromto="0.06 -0.06 -0.03 0.09 -0.09 -0.16" size="0.006" material="frame" class="visual"/>
      <geom name="net_rim0" type="capsule" fromto="0.3200 0.0000 0.12 0.2956 0.1225 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim1" type="capsule" fromto="0.2956 0.1225 0.12 0.2263 0.2263 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim2" type="capsule" fromto="0.2263 0.2263 0.12 0.1225 0.2956 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim3" type="capsule" fromto="0.1225 0.2956 0.12 0.0000 0.3200 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim4" type="capsule" fromto="0.0000 0.3200 0.12 -0.1225 0.2956 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim5" type="capsule" fromto="-0.1225 0.2956 0.12 -0.2263 0.2263 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim6" type="capsule" fromto="-0.2263 0.2263 0.12 -0.2956 0.1225 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim7" type="capsule" fromto="-0.2956 0.1225 0.12 -0.3200 0.0000 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim8" type="capsule" fromto="-0.3200 0.0000 0.12 -0.2956 -0.1225 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim9" type="capsule" fromto="-0.2956 -0.1225 0.12 -0.2263 -0.2263 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim10" type="capsule" fromto="-0.2263 -0.2263 0.12 -0.1225 -0.2956 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim11" type="capsule" fromto="-0.1225 -0.2956 0.12 -0.0000 -0.3200 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim12" type="capsule" fromto="-0.0000 -0.3200 0.12 0.1225 -0.2956 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim13" type="capsule" fromto="0.1225 -0.2956 0.12 0.2263 -0.2263 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim14" type="capsule" fromto="0.2263 -0.2263 0.12 0.2956 -0.1225 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_rim15" type="capsule" fromto="0.2956 -0.1225 0.12 0.3200 -0.0000 0.12" size="0.006" material="net_rim" class="visual"/>
      <geom name="net_post0" type="capsule" fromto="0.1000 0.0000 0.0 0.3200 0.0000 0.12" size="0.004" material="net_rim" class="visual"/>
      <geom name="net_post1" type="capsule" fromto="0.0500 0.0866 0.0 0.1600 0.2771 0.12" size="0.004" material="net_rim" class="visual"/>
      <geom name="net_post2" type="capsule" fromto="-0.0500 0.0866 0.0 -0.1600 0.2771 0.12" size="0.004" material="net_rim" class="visual"/>
      <geom name="net_post3" type="capsule" fromto="-0.1000 0.0000 0.0 -0.3200 0.0000 0.12" size="0.004" material="net_rim" class="visual"/>
      <geom name="net_post4" type="capsule" fromto="-0.0500 -0.0866 0.0 -0.1600 -0.2771 0.12" size="0.004" material="net_rim" class="visual"/>
      <geom name="net_post5" type="capsule" fromto="0.0500 -0.0866 0.0 0.1600 -0.2771 0.12" size="0.004" material="net_rim" class="visual"/>
      <!-- Collision: a disc spanning the rotors and a box down to the skids. -->
      <geom name="collision_disc" type="cylinder" size="0.32 0.04" pos="0 0 0.02" class="collision"/>
      <geom name="collision_skids" type="box" size="0.1 0.1 0.08" pos="0 0 -0.08" class="collision"/>
      <site name="rotor0" pos="0.18620 0.10750 0.03" size="0.01"/>
      <site name="rotor1" pos="0.00000 0.21500 0.03" size="0.01"/>
      <site name="rotor2" pos="-0.18620 0.10750 0.03" size="0.01"/>
      <site name="rotor3" pos="-0.18620 -0.10750 0.03" size="0.01"/>
      <site name="rotor4" pos="-0.00000 -0.21500 0.03" size="0.01"/>
      <site name="rotor5" pos="0.18620 -0.10750 0.03" size="0.01"/>
    </body>
  </worldbody>
  <actuator>
    <!-- Rotor thrust along the rotor axis (body +z) in N, with the reaction yaw
         moment 0.016 m x thrust; the sign alternates with the spin direction.
         Motor lag (first order, different up/down time constants) is applied by
         the sim layer to the commanded thrust before it reaches ctrl. -->
    <general name="thrust0" site="rotor0" gear="0 0 1 0 0 -0.016" ctrllimited="true" ctrlrange="0 6"/>
    <general name="thrust1" site="rotor1" gear="0 0 1 0 0 0.016" ctrllimited="true" ctrlrange="0 6"/>
    <general name="thrust2" site="rotor2" gear="0 0 1 0 0 -0.016" ctrllimited="true" ctrlrange="0 6"/>
    <general name="thrust3" site="rotor3" gear="0 0 1 0 0 0.016" ctrllimited="true" ctrlrange="0 6"/>
    <general name="thrust4" site="rotor4" gear="0 0 1 0 0 -0.016" ctrllimited="true" ctrlrange="0 6"/>
    <general name="thrust5" site="rotor5" gear="0 0 1 0 0 0.016" ctrllimited="true" ctrlrange="0 6"/>
  </actuator>
</mujoco>
