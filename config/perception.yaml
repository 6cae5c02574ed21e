# Defaults of the camera, the detectors and the videos (issue 4). Like every
# config/*.yaml this is embedded in the binary and is the schema for overrides:
# unknown keys are rejected. docs/PERCEPTION.md explains each key.

camera:
  # Nominal intrinsics (SPEC): detections are reported in these pixels.
  # MuJoCo 2.2.2 renders square pixels only, so fx_px must equal fy_px; the MJCF
  # up_camera's fovy is set from them (2 atan(height/2 / fy)).
  width_px: 2048
  height_px: 1536
  fx_px: 1140.0
  fy_px: 1140.0
  rate_hz: 30.0              # camera frames per second, [0.1, 500]
  latency_s: 0.0             # frame → planner delay, s, [0, 1]
  # Random frame losses (docs/DYNAMICS.md): a long-run fraction dropout_rate of
  # frames is lost (no detection), in runs of dropout_mean_burst_frames on average.
  dropout_rate: 0.0          # [0, 0.9]
  dropout_mean_burst_frames: 1.0  # >= 1, and rate/(1 - rate) <= this (1/(1 - rate): independent losses)
  # Exposure blur (docs/PERCEPTION.md): a frame integrates [t - exposure_s, t],
  # drawn as exposure_samples sub-frames (rendered) or projections (analytic).
  exposure_s: 0.0            # s, [0, 0.1]; 0 = no blur
  exposure_samples: 5        # [2, 32]
  # Resolution the rendered detector works at (same aspect as the nominal image;
  # intrinsics are scaled, output stays in nominal pixels). 0 = nominal.
  detection_width_px: 0
  detection_height_px: 0
  # A pointed camera (docs/PERCEPTION.md "Gimbal"): the same camera on a gimbal
  # that turns its optical axis towards the target estimate (the camera track,
  # else the cue's or the designation's), its angles known. Off: fixed upward.
  # Pilots that fly on the camera's pixels in the body frame (rmp) refuse it.
  gimbal:
    enabled: false
    max_angle_deg: 80.0      # optical axis from the body's up axis, deg, (0, 90]
    rate_dps: 360.0          # slew rate along the great circle, deg/s, (0, 3600]

detector:
  kind: rendered             # rendered | analytic
  max_range_m: 30.0          # farther → no detection
  min_area_px: 4.0           # apparent area, nominal pixels; smaller → no detection
  min_depth_m: 0.05          # camera-frame depth at or below → no detection (behind / level)
  target_size_m: 0.4         # D of the noise model (rotor tip to tip)
  target_area_m2: 0.0303     # silhouette from below (analytic area rule)
  # analytic: also no detection when terrain cuts the line of sight (one mj_ray)
  analytic_terrain_occlusion: true
  # rendered:
  hide_non_target: true      # draw only the target (+ terrain when it may occlude)
  occlusion_margin_m: 0.5    # terrain drawn when the line of sight comes this close to it
  roi: true                  # render only the window the target can reach (bit-identical to the full frame); false: full frames
  calibrate: true            # calibrate the target's silhouette moments from renders
  border_blobs: auto         # a blob touching the frame's border: drop (no detection) | keep (measured) | auto (keep in world.profile thesis, else drop)
  colour:                    # target-coloured pixel: r >= min_r, g <= max_g, b >= min_b
    min_r: 160
    max_g: 90
    min_b: 160
  noise:                     # SPEC "Sensing noise", applied to both detectors
    enabled: true
    std_px: 3.0              # stationary std of u and v
    size_error_px: 3.0       # size error behind the distance std
    correlation_time_s: 0.5  # Gauss–Markov correlation time, 0 = white

video:
  camera: true               # DIR/camera.mp4: up camera + mode grid overlay
  chase: true                # DIR/chase.mp4: third person
  camera_width_px: 1024      # even sizes (yuv420p)
  camera_height_px: 768
  chase_width_px: 960
  chase_height_px: 540
  fps: 30.0
  crf: 23                    # x264 quality, [0, 51]
  preset: veryfast           # x264 preset
  # Chase view when the model has no camera named "chase":
  chase_distance_m: 5.0      # closest; farther as needed to keep both in the middle 80 %
  chase_azimuth_deg: 225.0
  chase_elevation_deg: -10.0
  # Chase-video decorations (none changes a flight):
  chase_trail_s: 3.0         # trails of carrier and target over the last s, [0, 60]; 0 = none
  chase_inset_fraction: 0.2  # the upward camera's inset, fraction of the chase width, [0, 0.5]; 0 = none
  chase_telemetry: true      # the strip of time, distance, relative speed, mode
  chase_framing:             # how the chase camera frames the pair (docs/PERCEPTION.md "Chase view")
    min_fill: 0.65           # come closer than chase_distance_m until the pair fills this of the height, [0, 0.95]; 0 = never
    closest_distance_m: 1.0  # closest the camera comes, (0, 100], <= chase_distance_m
    box_ndc: 0.8             # both bodies inside the middle box_ndc of the frame, (0, 1]
    aim_box_ndc: 0.72        # the smoothed camera aims at this smaller box, (0, box_ndc]
    body_radius_m: 0.35      # bounding sphere of either body when no drawn geoms are given, (0, 5]
    time_constant_s: 0.3     # filter of lookat, distance, elevation, [0, 10]
    closing_time_constant_s: 0.1  # the distance's filter while it shrinks, [0, 10]
    min_side_angle_deg: 45.0 # a steep pair is seen at least this far off the viewing direction, [0, 90]

# The HTML report's 3D replay of this flight (rmpcatch report --html; read by the
# page from summary.json, never by the flight: docs/CAMPAIGNS.md "HTML report").
replay:
  trail_s: 0.0               # trails over the last s of the replay, [0, 3600]; 0 = the whole flight so far
  frustum_depth_m: 4.0       # the up camera's frustum drawn this deep, (0, 100]
  follow_min_distance_m: 2.5 # follow view: behind the carrier at 1.6 x distance + 2 m, within [min, max]
  follow_max_distance_m: 25.0  # (follow_min_distance_m, 1000]
  hidden_layers: []          # layers that start hidden: trails, estimate, frustum, plan, covariance, decoys, terrain

render:
  # The GL context the rendered detector and the videos draw in (docs/PERCEPTION.md
  # "Render backends"): osmesa (Mesa's off-screen llvmpipe) | egl (a surfaceless
  # EGL context: the GPU's EGL device where there is one, else Mesa's llvmpipe)
  # | auto (egl when a context can be made, else osmesa). One backend per process.
  # summary.json's render.backend is the one used.
  backend: osmesa
