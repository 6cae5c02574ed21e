#include "rmpcatch/estimation/params.hpp"

#include <stdexcept>
#include <string>

namespace rmpcatch::estimation {

namespace {
void require(const Range& r, double x, const std::string& field) {
  if (!r.contains(x)) throw std::invalid_argument("estimator params: " + field + " must be in " + r.str());
}
}  // namespace

void validate(const EstimatorParams& p) {
  require(limits::kNonNegative, p.noise.std_px, "noise.std_px");
  require(limits::kNonNegative, p.noise.size_error_px, "noise.size_error_px");
  require(limits::kPositive, p.noise.target_size_m, "noise.target_size_m");
  require(limits::kNonNegative, p.noise.correlation_time_s, "noise.correlation_time_s");
  require(limits::kNonNegative, p.noise.white_std_px, "noise.white_std_px");
  require(limits::kNonNegative, p.noise.white_depth_fraction, "noise.white_depth_fraction");
  require(limits::kModelCount, static_cast<double>(p.models.size()), "models (count)");
  double prob_sum = 0.0;
  for (std::size_t i = 0; i < p.models.size(); ++i) {
    const MotionModelParams& m = p.models[i];
    const std::string name = "models[" + std::to_string(i) + "].";
    require(limits::kPositive, m.process_noise_psd, name + "process_noise_psd");
    require(limits::kPositive, m.mean_sojourn_s, name + "mean_sojourn_s");
    require(limits::kNonNegative, m.initial_probability, name + "initial_probability");
    prob_sum += m.initial_probability;
  }
  require(limits::kPositive, prob_sum, "models[].initial_probability (sum)");
  require(limits::kPositive, p.cv_acceleration_std_m_s2, "cv_acceleration_std_m_s2");
  require(limits::kPositive, p.init_velocity_std_m_s, "init_velocity_std_m_s");
  require(limits::kPositive, p.init_acceleration_std_m_s2, "init_acceleration_std_m_s2");
  require(limits::kProbability, p.gate_probability, "gate_probability");
  require(limits::kNonNegative, p.gate_extra_std_m, "gate_extra_std_m");
  require(limits::kRejections, static_cast<double>(p.reinit_after_rejections), "reinit_after_rejections");
  require(limits::kNonNegative, p.history_s, "history_s");
  require(limits::kPositive, p.lost_after_s, "lost_after_s");
  require(limits::kPositive, p.lost_position_std_m, "lost_position_std_m");
}

}  // namespace rmpcatch::estimation
