# Defaults of the trajectory-tracking controller (control/, docs/CONTROLLER.md).
# Embedded into the binary; this file is the schema of the `controller:` keys a
# scenario file or --set may override. Gains are in acceleration units (mass and
# inertia are factored out), so they shape the closed-loop dynamics directly.
# Tuned for the RotorS firefly airframe with motor lag (0.0125 s up / 0.025 s down).

controller:
  rate_hz: 500.0             # update rate, Hz, [1, 1e5]; must divide the physics rate (sim.timestep_s)

  position:                  # a = -kp e_p - kv e_v - ki ∫e_p dt + a_ref (world frame, e = state - reference)
    kp_xy_per_s2: 7.5        # horizontal position gain, (m/s²)/m, >= 0
    kp_z_per_s2: 16.0        # vertical position gain, (m/s²)/m, >= 0
    kv_xy_per_s: 4.5         # horizontal velocity gain, (m/s²)/(m/s), >= 0
    kv_z_per_s: 8.0          # vertical velocity gain, (m/s²)/(m/s), >= 0
    ki_xy_per_s3: 0.0        # horizontal integral gain, (m/s²)/(m s), >= 0 (0 = off)
    ki_z_per_s3: 2.0         # vertical integral gain, (m/s²)/(m s), >= 0 (removes mass/thrust bias)
    integral_limit_mps2: 2.0 # bound on each component of the integral term, m/s², >= 0
    acceleration_feedforward: true  # add the reference acceleration a_ref

  thrust:                    # limits on the desired thrust vector (vertical part served first)
    max_tilt_deg: 45.0       # angle of the thrust vector from world +z, deg, (0, 90)
    min_fraction: 0.1        # min collective thrust / total rotor capacity, [0, 1)
    max_fraction: 0.9        # max collective thrust / total rotor capacity, (min_fraction, 1]

  attitude:                  # ω_cmd = -k_att ∘ e_R, e_R = ½ vee(R_dᵀR - RᵀR_d), body frame
    gain_per_s: [8.0, 8.0, 2.0]        # roll, pitch, yaw: (rad/s) per unit e_R, > 0
    rate_limit_radps: [5.0, 5.0, 2.0]  # |ω_cmd| bound per body axis, rad/s, > 0

  rate:                      # α_cmd = k_rate ∘ (ω_cmd - ω); torque τ = J α_cmd + ω × Jω
    gain_per_s: [20.0, 20.0, 5.0]      # roll, pitch, yaw: (rad/s²) per (rad/s), > 0

  allocation:                # rotor allocation when a demand leaves the rotor limits (docs/CONTROLLER.md)
    collective_raise: auto   # may the collective rise above the demand to make room for roll/pitch torque?
                             # allow (every pilot before 2026-12-23, the thesis) | forbid (scale the torque
                             # instead) | auto (the pilot's choice: forbid for the interceptor, allow otherwise)
