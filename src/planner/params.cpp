#include "rmpcatch/planner/params.hpp"

#include <cmath>

namespace rmpcatch::planner {

const char* modeName(Mode m) {
  switch (m) {
    case Mode::kFollow: return "follow";
    case Mode::kCatch: return "catch";
    case Mode::kRecover: return "recover";
    case Mode::kPreventGroundCrash: return "prevent_ground_crash";
    case Mode::kRecoverDistance: return "recover_distance";
  }
  return "unknown";
}

const char* profileName(Profile p) { return p == Profile::kInterceptor ? "interceptor" : "thesis"; }

bool modeFromName(const std::string& name, Mode* out) {
  for (std::size_t i = 0; i < kModeCount; ++i) {
    const Mode m = static_cast<Mode>(i);
    if (name == modeName(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

const DampingColumn& PlannerParams::dampingColumn() const {
  std::size_t best = 0;
  double best_gap = std::fabs(damping[0].target_speed_mps - target_speed_mps);
  for (std::size_t i = 1; i < damping.size(); ++i) {
    const double gap = std::fabs(damping[i].target_speed_mps - target_speed_mps);
    if (gap <= best_gap) {  // "<=": a tie picks the later (faster) column
      best = i;
      best_gap = gap;
    }
  }
  return damping[best];
}

}  // namespace rmpcatch::planner
