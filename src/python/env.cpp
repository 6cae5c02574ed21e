#include "env.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bindings.hpp"
#include "convert.hpp"
#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/flight/video_observer.hpp"
#include "rmpcatch/sim/world.hpp"

namespace rmpcatch::python {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
std::string formatHz(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
}

const std::array<ObsElement, kObsSize>& observationLayout() { return flight::policyObservationLayout(); }

std::uint64_t nextEpisodeSeed(std::uint64_t seed) { return deriveSeed(seed, 1); }

RewardKind rewardKindOf(const std::string& name) {
  if (name == "catch") return RewardKind::kCatch;
  if (name == "distance") return RewardKind::kDistance;
  throw std::invalid_argument("reward: must be 'catch' or 'distance' (or a reward_fn), got '" + name + "'");
}

const char* rewardKindName(RewardKind kind) { return kind == RewardKind::kCatch ? "catch" : "distance"; }

const std::array<const char*, kRewardTerms>& rewardTermNames() {
  static const std::array<const char*, kRewardTerms> names = {"progress", "distance", "tracking", "catch", "failure"};
  return names;
}

EnvCore::EnvCore(const std::optional<std::string>& scenario, const std::vector<std::string>& sets,
                 double max_episode_s, ActionKind action, RewardKind reward, bool normalized_actions,
                 double step_rate_hz)
    : scenario_file_(scenario), sets_(sets), max_episode_s_(max_episode_s), action_kind_(action),
      reward_kind_(reward), normalized_(normalized_actions), step_rate_hz_(step_rate_hz) {
  build(sets_);
}

void EnvCore::build(const std::vector<std::string>& sets) {
  config::ScenarioParams scenario = config::loadScenario(scenarioArg(scenario_file_), sets);
  std::unique_ptr<ActionPilot> pilot;
  std::uint64_t period = 0;
  if (builtinPilot()) {
    // The scenario's pilot at its own rate; a step is 1/step_rate_hz.
    const double ticks = 1.0 / (step_rate_hz_ * scenario.world.timestep_s);
    if (!(ticks >= 1.0 - 1e-9) || std::abs(ticks - std::round(ticks)) > 1e-6 * ticks) {
      throw std::invalid_argument("action_rate_hz: must divide the physics rate (" +
                                  formatHz(1.0 / scenario.world.timestep_s) + " Hz, 1/sim.timestep_s), got " +
                                  formatHz(step_rate_hz_));
    }
    period = static_cast<std::uint64_t>(std::llround(ticks));
  } else {
    pilot = std::make_unique<ActionPilot>(action_kind_, scenario.controller.rate_limit_radps);
    scenario.pilot.kind = pilot->kind();
  }
  ActionPilot* p = pilot.get();
  noteFlight(scenario);
  std::unique_ptr<flight::Flight> flight = runner::makeFlight(scenario, false, std::move(pilot), &resources_);
  if (p) period = flight->pilotPeriodTicks();
  Action low = Action::Zero(), high = Action::Zero();
  if (p) p->actionBounds(flight->envelope(), low, high);
  if (flight_ && (low != action_low_ || high != action_high_ || period != period_ticks_)) {
    throw std::invalid_argument(
        "options: set changes the action space or the action period (an envelope, mass, thrust, rate limit or timestep "
        "key); such keys can only be set when the env is made (overrides=)");
  }
  scenario_ = std::move(scenario);
  pictures_.reset();
  frame_mirror_.env = this;
  flight->attach(frame_mirror_);
  flight_ = std::move(flight);
  if (image_picture_) image_picture_->invalidate();  // a new model may sit where the old one was
  pilot_ = p;
  period_ticks_ = period;
  action_low_ = low, action_high_ = high;
  limit_ticks_ = 0;
  if (max_episode_s_ > 0.0) {
    limit_ticks_ = static_cast<std::uint64_t>(std::ceil(max_episode_s_ / flight_->timestep_s() - 1e-9));
  }
  started_ = terminated_ = truncated_ = false;
}

void EnvCore::configure(const std::vector<std::string>& extra) {
  if (extra == extra_) return;
  std::vector<std::string> sets = sets_;
  sets.insert(sets.end(), extra.begin(), extra.end());
  build(sets);  // throws before anything changes
  extra_ = extra;
}

double EnvCore::episodeLimit_s() const {
  const double own = limit_ticks_ ? static_cast<double>(limit_ticks_) * flight_->timestep_s() : kInf;
  return std::min(own, scenario_.duration_s);
}

void EnvCore::reset(std::uint64_t seed) {
  seed_ = seed;
  error_.clear();
  flight_->reset(seed);
  started_ = true;
  terminated_ = truncated_ = false;
  reward_ = return_ = 0.0;
  terms_.fill(0.0);
  steps_ = 0;
  pictures_.reset();
  image_frame_due_ = false;
  image_now_ = true;  // the picture at t = 0
  observe();
  potential_ = -CatchReward::kProgressPerM * std::min(distance_m_, CatchReward::kScale_m);
}

void EnvCore::step(const Action& action) {
  if (!started_) throw std::logic_error("env: step() before reset()");
  if (done()) throw std::logic_error("env: step() after the episode ended (terminated or truncated): call reset()");
  if (!pilot_) {
    // A built-in pilot flies: no action.
  } else if (normalized_) {
    // [-1, 1] per element onto the action box, affinely (0: the box's centre).
    Action a = Action::Zero();
    for (int i = 0; i < actionSize(); ++i) a[i] = flight::fromNormalizedAction(action[i], action_low_[i], action_high_[i]);
    pilot_->setAction(a);
  } else {
    pilot_->setAction(action);
  }
  const std::uint64_t k0 = flight_->tick();
  std::uint64_t end = k0 + period_ticks_;
  if (limit_ticks_) end = std::min(end, limit_ticks_);  // the last step stops at max_episode_s
  try {
    while (flight_->tick() < end && flight_->step()) {
    }
  } catch (const sim::SimulationError& e) {
    error_ = e.what();  // the flight ended in error (outcome "error")
  }
  const double flown_s = static_cast<double>(flight_->tick() - k0) * flight_->timestep_s();
  observe();
  ++steps_;
  if (flight_->ended()) {
    const flight::Outcome o = flight_->outcome();
    if (o == flight::Outcome::kTimeout || o == flight::Outcome::kFollowed || o == flight::Outcome::kEscaped) {
      truncated_ = true;
    } else {
      terminated_ = true;
    }
  } else if (limit_ticks_ && flight_->tick() >= limit_ticks_) {
    truncated_ = true;
  }
  computeReward(flown_s);
  return_ += reward_;
}

void EnvCore::computeReward(double flown_s) {
  terms_.fill(0.0);
  double& progress = terms_[0];
  double& distance = terms_[1];
  double& tracking = terms_[2];
  double& caught = terms_[3];
  double& failure = terms_[4];
  const bool was_caught = terminated_ && flight_->outcome() == flight::Outcome::kCaught;
  const bool failed = terminated_ && !was_caught;
  if (reward_kind_ == RewardKind::kDistance) {
    distance = -distance_m_ * flown_s;
    if (was_caught) caught = kCaughtBonus;
    if (failed) failure = kFailurePenalty;
  } else {
    using W = CatchReward;
    // The progress potential ends at its best (0) with a catch and at its worst (-w_p D) with a failure.
    const double potential = was_caught ? 0.0
                             : failed   ? -W::kProgressPerM * W::kScale_m
                                        : -W::kProgressPerM * std::min(distance_m_, W::kScale_m);
    progress = potential - potential_;
    potential_ = potential;
    distance = -W::kDistancePerS * std::min(distance_m_ / W::kScale_m, 1.0) * flown_s;
    tracking = obs_[19] > 0.0 ? W::kTrackingPerS * flown_s : 0.0;
    const double left_s = std::max(0.0, episodeLimit_s() - flight_->time_s());
    if (was_caught) caught = W::kCatchBonus + W::kTimeLeftPerS * left_s;
    if (failed) failure = -(W::kFailurePenalty + W::kTimeLeftPerS * left_s);
  }
  reward_ = 0.0;
  for (double t : terms_) reward_ += t;
}

const render::Image& EnvCore::picture(View view, int width, int height) {
  render::VideoParams vp = scenario_.perception.video;
  const bool chase = view == View::kChase;
  int& w = chase ? vp.chase_width_px : vp.camera_width_px;
  int& h = chase ? vp.chase_height_px : vp.camera_height_px;
  if (!pictures_ || w != width || h != height) {
    w = width, h = height;
    pictures_ = std::make_unique<render::FlightVideo>(flight_->renderer(), vp);
  }
  pictures_->draw(flight_->world(), flight::videoOverlay(*flight_), !chase, chase);
  picture_ = chase ? pictures_->lastChaseFrame() : pictures_->lastCameraFrame();
  picture_.toTopDown();
  return picture_;
}

void EnvCore::setImageObservation(int size, bool sky) {
  image_size_ = size;
  image_sky_ = sky;
  image_.assign(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 3, 0);
  image_picture_.reset();
  if (size > 0) {
    render::SmallPictureParams p;
    p.size_px = size;
    p.sky = sky;
    p.slices = kImageSlices, p.stacks = kImageStacks, p.quads = kImageQuads;
    image_picture_ = std::make_unique<render::SmallPicture>(p, scenario_.perception.render_backend);
  }
}

void EnvCore::FrameMirror::onCameraFrame(const flight::Flight& f, const Detection& raw, const Detection& measured) {
  (void)raw, (void)measured;
  if (env->image_size_ <= 0) return;
  env->image_mirror_.update(f.world());  // the pose of this frame (a copy and kinematics: microseconds)
  env->image_frame_due_ = true;
}

void EnvCore::observeImage() {
  if (image_size_ <= 0) return;
  const sim::World& world = flight_->world();
  const bool now = image_now_ || !flight_->cameraOn();
  if (!now && !image_frame_due_) return;  // no new camera frame: the image is held
  const mjData* pose = now ? image_mirror_.update(world) : image_mirror_.data(world.renderModel());
  image_frame_due_ = image_now_ = false;
  image_picture_->draw(world.renderModel(), pose, world.upCameraId(), &image_);
  ++image_renders_;
}

void EnvCore::observe() {
  observeImage();
  obs_ = flight::policyObservation(*flight_);  // the learned pilot's observation too (flight/policy_io.hpp)
  const flight::Flight& f = *flight_;
  distance_m_ = (f.targetPosition() - f.world().carrierState().p_world).norm();
  if (!std::isfinite(distance_m_)) distance_m_ = 0.0;
}

namespace {
// How long a team thread (and the caller, for the others) spins before it
// blocks: about one step of the Python side between two calls.
constexpr auto kSpin = std::chrono::microseconds(100);

template <class Pred>
bool spinFor(const Pred& done) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int i = 0;; ++i) {
    if (done()) return true;
    if ((i & 63) == 63) {
      if (std::chrono::steady_clock::now() >= until) return false;
      std::this_thread::yield();
    }
  }
}
}  // namespace

ThreadTeam::ThreadTeam(int n) : n_(std::max(1, n)), errors_(static_cast<std::size_t>(n_)) {
  for (int w = 1; w < n_; ++w) threads_.emplace_back([this, w] { loop(w); });
}

ThreadTeam::~ThreadTeam() {
  {
    std::lock_guard<std::mutex> lk(mu_);
    quit_.store(true);
  }
  start_cv_.notify_all();
  for (auto& t : threads_) t.join();
}

void ThreadTeam::run(const std::function<void(int)>& job) {
  if (n_ == 1) {
    job(0);
    return;
  }
  for (auto& e : errors_) e = nullptr;
  job_.store(&job);
  pending_.store(n_ - 1);
  {
    // Under the mutex: a thread that checked generation_ and is about to
    // sleep cannot miss this call's notify.
    std::lock_guard<std::mutex> lk(mu_);
    generation_.fetch_add(1);
  }
  start_cv_.notify_all();
  try {
    job(0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  if (!spinFor([this] { return pending_.load() == 0; })) {
    std::unique_lock<std::mutex> lk(mu_);
    done_cv_.wait(lk, [this] { return pending_.load() == 0; });
  }
  job_.store(nullptr);
  for (auto& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

void ThreadTeam::loop(int w) {
  std::uint64_t seen = 0;
  for (;;) {
    auto called = [&] { return quit_.load() || generation_.load() != seen; };
    if (!spinFor(called)) {
      std::unique_lock<std::mutex> lk(mu_);
      start_cv_.wait(lk, called);
    }
    if (quit_.load()) return;
    seen = generation_.load();
    try {
      (*job_.load())(w);
    } catch (...) {
      errors_[static_cast<std::size_t>(w)] = std::current_exception();
    }
    if (pending_.fetch_sub(1) == 1) {
      std::lock_guard<std::mutex> lk(mu_);  // the caller checks pending_ under it before sleeping
      done_cv_.notify_one();
    }
  }
}

}  // namespace rmpcatch::python
