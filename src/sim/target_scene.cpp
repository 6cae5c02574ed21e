#include "rmpcatch/sim/target_scene.hpp"

#include <cmath>
#include <stdexcept>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/common/seed_streams.hpp"

namespace rmpcatch::sim {

std::vector<DecoyKindParams> defaultDecoyKinds() {
  return {{DecoyLook::kBird, PathKind::kRandom, 5.0, 4.0 * M_PI / 180.0},
          {DecoyLook::kDrone, PathKind::kLinear, 2.0, -1.0},
          {DecoyLook::kBalloon, PathKind::kStationary, 0.0, -1.0}};
}

const DecoyKindParams& TargetSceneParams::decoyKind(int i) const {
  const int n = static_cast<int>(decoy_kinds.size());
  return decoy_kinds[static_cast<std::size_t>(((i % n) + n) % n)];
}

std::vector<DecoyLook> TargetSceneParams::decoyLooks() const {
  std::vector<DecoyLook> looks;
  for (int i = 0; i < decoy_count; ++i) looks.push_back(decoyKind(i).look);
  return looks;
}

TargetScene::TargetScene(TargetSceneParams params, TargetPath::HeightFn terrain_height)
    : params_(std::move(params)), height_(std::move(terrain_height)) {
  if (params_.decoy_count > 0 && params_.decoy_kinds.empty()) {
    throw std::invalid_argument("target scene: decoys need at least one kind");
  }
}

void TargetScene::reset(const Vec3& target_start, std::uint64_t seed) {
  const std::uint64_t path_seed = streamSeed(seed, SeedStream::kTargetPath);
  target_ = std::make_unique<TargetPath>(params_.path, target_start, path_seed, height_);
  evader_.reset();
  t_s_ = 0.0;
  if (params_.path.kind == PathKind::kEvader) {
    // It cruises along the heading its path drew (phi, theta), and jinks
    // from a stream of its own derived from the path's.
    const double th = target_->theta(), ph = target_->phi();
    const Vec3 heading(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    EvaderParams ep = params_.evader;
    const double ground = height_ ? height_(target_start.x(), target_start.y()) : 0.0;
    ep.floor_z_m = ground + params_.path.floor_clearance_m;
    ep.ceiling_z_m = ground + ep.ceiling_above_ground_m;
    evader_ = std::make_unique<Evader>(ep, target_start, heading, deriveSeed(path_seed, 1));
  }
  drift_ = params_.wind ? std::make_unique<TargetDrift>(params_.wind_response) : nullptr;
  resetDecoys(target_start, seed);
}

// Each decoy draws its start (distance, azimuth, elevation) from the decoy
// stream in decoy order, and its path from a stream of its own.
void TargetScene::resetDecoys(const Vec3& target_start, std::uint64_t seed) {
  decoys_.clear();
  if (params_.decoy_count <= 0) return;
  const std::uint64_t decoy_seed = streamSeed(seed, SeedStream::kDecoys);
  Rng rng(decoy_seed);
  for (int i = 0; i < params_.decoy_count; ++i) {
    const DecoyKindParams& kind = params_.decoyKind(i);
    TargetPathParams dp = params_.path;
    dp.max_accel_mps2 = 0.0;
    dp.kind = kind.path;
    dp.speed_mps = kind.speed_mps;
    if (kind.random_dphi_rad >= 0.0) dp.random_dphi_rad = kind.random_dphi_rad;
    const double r = rng.uniform(params_.decoy_distance_min_m, params_.decoy_distance_max_m);
    const double az = rng.uniform(0.0, 2.0 * M_PI), el = rng.uniform(-0.5, 0.5);
    const Vec3 start = target_start + r * Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    decoys_.push_back(
        std::make_unique<TargetPath>(dp, start, deriveSeed(decoy_seed, static_cast<std::uint64_t>(i) + 1), height_));
  }
}

void TargetScene::step(double dt, const SceneInput& in) {
  if (evader_) {
    if (!in.carrier) throw std::logic_error("target scene: an evader needs the carrier's state each step");
    evader_->step(t_s_, dt, in.carrier->p_world, in.carrier->v_world);
  } else {
    target_->advance(dt);
  }
  t_s_ += dt;
  if (drift_ && in.wind_world) drift_->advance(*in.wind_world, dt);
  for (auto& d : decoys_) d->advance(dt);
}

void TargetScene::place(World& world) const {
  if (world.netPhysics()) {
    world.setTargetReference(targetPosition(), targetVelocity());  // the body steers to its path
  } else {
    world.setTargetPosition(targetPosition());
  }
  if (target_->hasAttitude()) world.setTargetOrientation(target_->attitude());
  for (std::size_t i = 0; i < decoys_.size(); ++i) world.setDecoyPosition(static_cast<int>(i), decoys_[i]->position());
}

Vec3 TargetScene::targetPosition() const {
  const Vec3& p = evader_ ? evader_->position() : target_->position();
  return drift_ ? Vec3(p + drift_->offset()) : p;
}

Vec3 TargetScene::targetVelocity() const {
  const Vec3& v = evader_ ? evader_->velocity() : target_->velocity();
  return drift_ ? Vec3(v + drift_->velocity()) : v;
}

void TargetScene::decoyVelocities(std::vector<Vec3>& out) const {
  out.resize(decoys_.size());
  for (std::size_t i = 0; i < decoys_.size(); ++i) out[i] = decoys_[i]->velocity();
}

}  // namespace rmpcatch::sim
