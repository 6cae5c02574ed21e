estimator:
  # The target estimator of the camera pilots (docs/ESTIMATION.md): an IMM of
  # up to 4 motion models over the delivered detections and the carrier's pose.
  # Its sensor-noise model follows detector.noise (and the odometry noise when
  # on); these are the filter's own choices. Defaults: three nearly
  # constant-velocity models (straight flight, the SPEC random path, a manoeuvre).
  oracle: false              # true: the pilots get the target's truth (p, v, a) instead of the estimate
                             # whenever the estimator has a track: an ablation (docs/ESTIMATION.md "Oracle")
  run: auto                  # auto: only when the pilot flies on the estimate (interceptor, pn, pursuit,
                             # Python pilots) or decoys are present; always: in every flight with the
                             # camera (the estimate metrics for the thesis planner too). auto | always
  models:                    # 1 to 4; every entry needs all four keys
    - {kind: constant_velocity, process_noise_psd: 0.005, mean_sojourn_s: 2.0, initial_probability: 0.8}
    - {kind: constant_velocity, process_noise_psd: 0.6, mean_sojourn_s: 4.0, initial_probability: 0.1}
    - {kind: constant_velocity, process_noise_psd: 15.0, mean_sojourn_s: 0.5, initial_probability: 0.1}
  # kind: constant_velocity (psd m²/s³) | constant_acceleration (psd m²/s⁵); psd > 0;
  # mean_sojourn_s > 0; initial_probability >= 0 (normalised; sum > 0)
  cv_acceleration_std_m_s2: 0.05   # residual std of a in constant-velocity models, (0, 100]
  init_velocity_std_m_s: 3.0       # prior velocity std at a new track, m/s, (0, 100]
  init_acceleration_std_m_s2: 1.0  # prior acceleration std, m/s², (0, 100]
  gate_probability: 0.9999         # innovation gate mass (chi-square, 3 dof), (0, 1)
  gate_extra_std_m: 0.5            # extra std per axis for the gate only, m, [0, 100]
  reinit_after_rejections: 15      # consecutive gated detections that restart the track, [1, 10000]
  history_s: 0.5                   # state history for delayed (latency) detections, s, [0, 10]
  lost_after_s: 2.0                # no accepted detection this long: track lost, s, (0, 100]
  lost_position_std_m: 4.0         # ... or a position std above this, m, (0, 1000]
  white_std_px: 0.3                # white lateral noise added to the coloured SPEC model, px, [0, 100]
  white_depth_fraction: 0.05       # white depth noise as a fraction of the SPEC depth std, [0, 10]
