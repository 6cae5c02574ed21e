#pragma once
// Every parameter of the planner, as a plain struct. Defaults are the thesis's
// (Table 3.1, Table 3.2, §3.3–3.6) or SPEC's; values the thesis does not give
// are marked "ours". config/planner.yaml mirrors this struct one to one and is
// read by experiments/load_planner.hpp.
#include <array>
#include <cstddef>
#include <string>

#include "rmpcatch/planner/interceptor.hpp"
#include "rmpcatch/rmp/soft_normalization.hpp"

namespace rmpcatch::planner {

/// The five flight modes of thesis §3.5.
enum class Mode { kFollow = 0, kCatch, kRecover, kPreventGroundCrash, kRecoverDistance };
inline constexpr std::size_t kModeCount = 5;

/// "follow", "catch", "recover", "prevent_ground_crash", "recover_distance".
const char* modeName(Mode m);
/// The mode called `name` (as modeName prints it); false if there is none.
bool modeFromName(const std::string& name, Mode* out);

/// How the leaves are combined in configuration space.
enum class Summation {
  kThesis,          ///< eq. 3.21–3.24 (the thesis's default)
  kMetricWeighted,  ///< eq. 3.1 + 3.2, resolved once at the root
};

/// Per-mode metrics and shaping (Table 3.2, §3.5).
struct ModeParams {
  double a_u = 1.0;    ///< image metric a_u,set (eq. 3.16/3.17)
  double a_v = 1.0;    ///< image metric a_v,set
  double a_d = 1.0;    ///< distance metric (eq. 3.14)
  double a_d2g = 0.0;  ///< ground metric (eq. 3.19)
  double image_z_column_scale = 0.5;  ///< multiplies the z column of J_uv in the pullback
  double d_goal_m = 5.0;              ///< distance goal (eq. 3.13)
  bool image_damper = true;           ///< β_uv term on (recover: off)
  bool distance_damper = true;        ///< β_d term on
  double beta_d_scale = 1.0;          ///< multiplies β_d (recover distance: 0.5, ours)
  /// Both dampers are off at integration points where d < this (catch: 1.5 m,
  /// ours; 0 = never).
  double dampers_off_below_m = 0.0;
  Summation summation = Summation::kThesis;
};

/// One column of Table 3.1 (damping by target speed).
struct DampingColumn {
  double target_speed_mps = 0.0;
  double beta_uv = 5.0;
  double beta_d = 5.0;
  double beta_d2g = 0.5;
  double alpha_d2g = 3.0;
};

/// Which RMP planner the rmp pilot flies (planner.profile).
enum class Profile {
  kThesis,       ///< the thesis's planner, bit for bit (planner.hpp)
  kInterceptor,  ///< the interceptor (interceptor.hpp)
};
const char* profileName(Profile p);

struct PlannerParams {
  Profile profile = Profile::kThesis;
  InterceptorParams interceptor;  ///< used by the interceptor profile only

  // --- policies (§3.3) ---
  double f_max_mps2 = 8.0;  ///< maximum acceleration f_max (eq. 3.13, 3.15, 3.18)
  /// Table 3.1, columns 0 / 2 / 4 m/s.
  std::array<DampingColumn, 3> damping{{{0.0, 5.0, 5.0, 0.5, 3.0},
                                        {2.0, 2.9, 5.0, 0.5, 3.0},
                                        {4.0, 1.8, 2.7, 0.5, 3.0}}};
  /// Picks the Table 3.1 column: the one whose speed is nearest (a tie picks
  /// the faster column).
  double target_speed_mps = 0.0;
  rmp::SoftNormalization soft_distance{1.0, 0.5};  ///< σ [m], c (thesis code)
  rmp::SoftNormalization soft_image{640.0, 0.05};  ///< σ [px], c (thesis code)
  double u_goal_px = 0.0;  ///< image goal (§3.5.1: centre)
  double v_goal_px = 0.0;

  // --- modes (Table 3.2, §3.5) ---
  std::array<ModeParams, kModeCount> modes{{
      // follow: equal weights, J_uv z column halved, d_goal 5 m
      {1.0, 1.0, 1.0, 0.0, 0.5, 5.0, true, true, 1.0, 0.0, Summation::kThesis},
      // catch: a_d 4, z column 0, d_goal 0, dampers off when very close
      {1.0, 1.0, 4.0, 0.0, 0.0, 0.0, true, true, 1.0, 1.5, Summation::kThesis},
      // recover: image weighted 5x, z column doubled, image damper off
      {5.0, 5.0, 1.0, 0.0, 2.0, 5.0, false, true, 1.0, 0.0, Summation::kThesis},
      // prevent ground crash: only the ground leaf
      {0.0, 0.0, 0.0, 1.0, 1.0, 5.0, true, true, 1.0, 0.0, Summation::kThesis},
      // recover distance: a_d 2, z column 0, β_d reduced
      {1.0, 1.0, 2.0, 0.0, 0.0, 5.0, true, true, 0.5, 0.0, Summation::kThesis},
  }};

  // --- mode switches (§3.5.4) ---
  Mode initial_mode = Mode::kFollow;     ///< mode before the first replanning (ours)
  bool catching_enabled = true;          ///< follow → catch allowed (off: follow-only runs)
  bool recover_distance_enabled = true;  ///< follow → recover distance allowed
  /// any → prevent ground crash allowed (off: the ground rule never fires; for
  /// the "does it crash without it" comparison, docs/SAFETY.md; ours)
  bool prevent_ground_crash_enabled = true;
  /// Image regions as a fraction of the image size, centred: a point is inside
  /// fraction q when |u| < q W/2 and |v| < q H/2, outside it when |u| > q W/2 or
  /// |v| > q H/2 (5 x 5 grid of Fig. 3.2).
  double catch_region_fraction = 0.2;           ///< inner fifth: follow → catch
  double follow_return_region_fraction = 0.6;   ///< inner three fifths: recover → follow
  double recover_region_fraction = 0.8;         ///< outside: outer fifth → recover
  double ground_enter_altitude_m = 2.0;         ///< any → prevent ground crash below
  double ground_exit_altitude_m = 2.2;          ///< leave it above
  /// Braking-distance look-ahead (ours; 0 = off, the thesis's rule): enter
  /// prevent ground crash when altitude < ground_enter + v_down² / (2 b), the
  /// height a descent at v_down needs to stop at deceleration b. Leaving uses
  /// the same margin above ground_exit.
  double ground_braking_decel_mps2 = 0.0;
  double recover_distance_enter_m = 17.0;       ///< follow → recover distance above
  double recover_distance_exit_m = 12.0;        ///< back to follow below
  double catch_no_recover_below_m = 1.5;        ///< catch never → recover when d < this (ours)

  // --- trajectory (§3.6, Algorithm 1) ---
  int num_points = 200;
  double dt_s = 0.01;

  // --- numerics and safety (ours) ---
  double min_target_height_m = 0.1;   ///< image map depth clamp; below = "not in the image"
  double min_ground_distance_m = 1e-3;  ///< ground policy distance clamp
  double metric_regularisation = 1e-9;  ///< relative ε of the root solve
  double accel_limit_mps2 = 16.0;       ///< final ‖a‖ cap (0 = none)

  const ModeParams& mode(Mode m) const { return modes[static_cast<std::size_t>(m)]; }
  ModeParams& mode(Mode m) { return modes[static_cast<std::size_t>(m)]; }
  /// The Table 3.1 column for target_speed_mps.
  const DampingColumn& dampingColumn() const;
};

}  // namespace rmpcatch::planner
