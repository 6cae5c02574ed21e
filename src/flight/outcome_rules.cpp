#include "rmpcatch/flight/outcome_rules.hpp"

#include <algorithm>
#include <cmath>

namespace rmpcatch::flight {

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::kRunning: return "running";
    case Outcome::kFollowed: return "followed";
    case Outcome::kCaught: return "caught";
    case Outcome::kLost: return "lost";
    case Outcome::kCrashed: return "crashed";
    case Outcome::kTimeout: return "timeout";
    case Outcome::kDiverged: return "diverged";
    case Outcome::kError: return "error";
    case Outcome::kCollision: return "collision";
    case Outcome::kEscaped: return "escaped";
    case Outcome::kBounced: return "bounced";
    case Outcome::kLanded: return "landed";
    case Outcome::kReleased: return "released";
  }
  return "?";
}

void EndRules::reset() {
  capture_ = CaptureEvent{};
  have_prev_rel_ = false;
  net_capture_ = NetCapture{};
  last_t_s_ = 0.0;
  inside_ = false;
  inside_since_s_ = 0.0;
  held_ = false;
  released_ = false;
}

Outcome EndRules::judge(const sim::World& world, const sim::TargetScene& scene, double t_s) {
  const CarrierState after = world.carrierState();
  if (world.diverged() || after.p_world.norm() > p_.max_distance_m || after.v_world.norm() > p_.max_speed_mps) {
    return Outcome::kDiverged;
  }
  if (world.carrierTouchesTerrain()) return Outcome::kCrashed;
  if (net_ && physics_) return netPhysicsRule(world, after, t_s);
  if (net_) return netRule(world, after, scene.targetVelocity(), t_s);
  if (catching_) {
    const Vec3 d = world.targetPosition() - after.p_world;
    if (d.head<2>().norm() < p_.catch_horizontal_m && std::fabs(d.z()) < p_.catch_vertical_m) return Outcome::kCaught;
  }
  return Outcome::kRunning;
}

namespace {

// The capture or collision at t_s: where the target's centre was in the
// carrier's frame, and the relative velocity.
void recordEvent(CaptureEvent& e, double t_s, const Vec3& point_body, const Vec3& v_rel, bool contact) {
  e.happened = true;
  e.t_s = t_s;
  e.point_body = point_body;
  e.miss_m = point_body.head<2>().norm();
  e.relative_velocity_world = v_rel;
  e.contact = contact;
}

}  // namespace

// A contact of the target with the carrier's body is a collision; the target's
// centre passing down through the ring plane inside the ring is a capture, if
// slow enough (else a collision).
Outcome EndRules::netRule(const sim::World& world, const CarrierState& after, const Vec3& target_velocity, double t_s) {
  const Mat3 R = after.q_world_body.toRotationMatrix();
  const Vec3 rel = R.transpose() * (world.targetPosition() - after.p_world);
  const Vec3 v_rel = target_velocity - after.v_world;
  const sim::NetRing& net = world.net();
  auto record = [&](const Vec3& point, bool contact) { recordEvent(capture_, t_s, point, v_rel, contact); };
  const sim::World::TargetContact contact = world.carrierTargetContact();
  if (contact.touching) {
    // A target meeting the net's pocket (every contact inside the ring, below
    // its plane) with its centre over the ring has entered the net: a tilted
    // target's lower edge reaches the pocket before its centre crosses the
    // ring's plane. Judged as a capture, at the centre, by the same speed rule.
    if (catching_ && contact.in_net_pocket && rel.head<2>().norm() < net.radius_m && rel.z() > 0.0) {
      record(rel, false);
      return v_rel.norm() <= p_.capture_speed_max_mps ? Outcome::kCaught : Outcome::kCollision;
    }
    record(rel, true);
    return Outcome::kCollision;
  }
  if (catching_ && have_prev_rel_ && prev_rel_body_.z() >= net.height_m && rel.z() < net.height_m) {
    const double s = (prev_rel_body_.z() - net.height_m) / (prev_rel_body_.z() - rel.z());
    const Vec3 cross = prev_rel_body_ + s * (rel - prev_rel_body_);
    if (cross.head<2>().norm() < net.radius_m) {
      record(cross, false);
      return v_rel.norm() <= p_.capture_speed_max_mps ? Outcome::kCaught : Outcome::kCollision;
    }
  }
  prev_rel_body_ = rel;
  have_prev_rel_ = true;
  return Outcome::kRunning;
}

// Net physics: a contact of the target body with the carrier's body is a
// collision; its first contact with the net (or its centre inside the pocket)
// is the entry. After it: caught once the centre has stayed inside the pocket
// (carrier frame: within the ring's radius, below its plane) for net_hold_s;
// bounced once it is out of every net contact and more than net_escape_m
// outside the ring (horizontally) or above its plane.
Outcome EndRules::netPhysicsRule(const sim::World& world, const CarrierState& after, double t_s) {
  const double dt = t_s - last_t_s_;
  last_t_s_ = t_s;
  const sim::World::NetContact contact = world.targetNetContact();
  const Mat3 R = after.q_world_body.toRotationMatrix();
  const Vec3 rel = R.transpose() * (world.targetPosition() - after.p_world);
  const Vec3 v_rel = world.targetBodyVelocity() - after.v_world;
  const sim::NetRing& net = world.net();
  if (contact.body) {
    recordEvent(capture_, t_s, rel, v_rel, true);
    return Outcome::kCollision;
  }
  if (!catching_) return Outcome::kRunning;
  if (released_) return Outcome::kCaught;  // the target has left the pocket on purpose
  const double horizontal = rel.head<2>().norm();
  const bool inside = horizontal < net.radius_m && rel.z() < net.height_m && rel.z() > 0.0;
  NetCapture& n = net_capture_;
  if (!n.entered) {
    if (!contact.net && !inside) return Outcome::kRunning;
    n.entered = true;
    n.entry_t_s = t_s;
    recordEvent(capture_, t_s, rel, v_rel, false);
    entry_z_m_ = after.p_world.z();
  }
  const double f = contact.force_world.norm();
  n.impulse_ns += f * dt;
  n.peak_force_n = std::max(n.peak_force_n, f);
  if (!held_) {
    n.altitude_loss_m = std::max(n.altitude_loss_m, entry_z_m_ - after.p_world.z());
    n.peak_tilt_rad = std::max(n.peak_tilt_rad, std::acos(std::clamp(R(2, 2), -1.0, 1.0)));
  }
  if (inside) {
    if (!inside_) {
      inside_ = true;
      inside_since_s_ = t_s;
    }
    n.retention_s += dt;
    if (held_ || t_s - inside_since_s_ >= p_.net_hold_s - 1e-9) {
      held_ = true;
      return Outcome::kCaught;
    }
    return Outcome::kRunning;
  }
  inside_ = false;
  if (!contact.net && (horizontal > net.radius_m + p_.net_escape_m || rel.z() > net.height_m + p_.net_escape_m)) {
    return Outcome::kBounced;
  }
  return Outcome::kRunning;
}

}  // namespace rmpcatch::flight
