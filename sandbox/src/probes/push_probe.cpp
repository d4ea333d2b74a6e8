#include "hierarch/sandbox/probes/push_probe.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hierarch/model/kinematics.hpp"

namespace hierarch::sandbox {
namespace {

constexpr int kSectors = 8;

int sectorOf(const Vector3& impulse) {
  const double pi = std::acos(-1.0);
  const double angle = std::atan2(impulse.y(), impulse.x());
  const int s = static_cast<int>(std::lround(angle / (pi / 4.0)));
  return ((s % kSectors) + kSectors) % kSectors;
}

}  // namespace

std::unique_ptr<PushProbe> PushProbe::create(const Scenario& scenario, const Controller& controller,
                                             SimulationWorld& world, const SceneLookup& scene, SimulationLog& log) {
  if (scenario.pushes.empty()) return nullptr;
  const int link = scene.link(scenario.pushes.node, scenario.pushes.frame);
  return std::unique_ptr<PushProbe>(new PushProbe(scenario, controller, world, link, log));
}

PushProbe::PushProbe(const Scenario& scenario, const Controller& controller, SimulationWorld& world, int link,
                     SimulationLog& log)
    : pushes_(scenario.pushes),
      model_(controller.model()),
      world_(world),
      link_(link),
      kin_(controller.model()),
      fx_col_(log.addColumn("push_fx")),
      fy_col_(log.addColumn("push_fy")),
      fz_col_(log.addColumn("push_fz")),
      floating_(controller.model().base == BaseType::Floating),
      largest_survived_(kSectors, 0.0) {
  for (const FootSpec& f : scenario.feet) {
    if (!model_.hasFrame(f.frame)) f.node.failAt("frame", "model '" + model_.name + "' has no frame '" + f.frame + "'");
    feet_.push_back(model_.frameIndex(f.frame));
  }
  window_.feet_at_push.assign(feet_.size(), Vector3::Zero());
  events_.reserve(pushes_.pushes.size() + 1);
}

void PushProbe::beforeUpdate(double t) {
  force_.setZero();
  // Sorted by time, all of one duration: those before first_active_ are over.
  const std::vector<Push>& all = pushes_.pushes;
  while (first_active_ < all.size() && t >= all[first_active_].at + pushes_.duration) ++first_active_;
  for (std::size_t k = first_active_; k < all.size() && all[k].at <= t; ++k) force_ += all[k].impulse / pushes_.duration;
  if (force_.squaredNorm() > 0.0)
    world_.setExternalForce(link_, force_, world_.linkPose(link_).translation);
  else
    world_.clearExternalForce();
}

const Vector3& PushProbe::footPosition(int foot) const {
  return kin_.oMf[feet_[static_cast<std::size_t>(foot)]].translation;
}

void PushProbe::openWindow(int push, const RobotState& state) {
  window_.push = push;
  window_.slip = 0.0;
  window_.failed_step = false;
  window_.min_base_height = floating_ ? state.q[2] : 0.0;
  for (std::size_t f = 0; f < feet_.size(); ++f) window_.feet_at_push[f] = footPosition(static_cast<int>(f));
}

void PushProbe::closeWindow() {
  if (window_.push < 0) return;
  const Push& p = pushes_.pushes[static_cast<std::size_t>(window_.push)];
  // Once down, down for good: a fallen robot does not stand up again here, and
  // the simulation of one on the ground may diverge (its base then read
  // anywhere, even above the fall height, its soles 1e28 m away).
  const bool down = down_since_ >= 0;
  const bool fell = down || (floating_ && !(window_.min_base_height >= pushes_.fall_height * base_height0_));
  const bool slipped = !down && window_.slip > pushes_.max_slip;
  const bool ok = !fell && !slipped && !window_.failed_step;
  const double size = p.impulse.norm();
  ++judged_;
  if (ok) {
    ++survived_;
    double& best = largest_survived_[static_cast<std::size_t>(sectorOf(p.impulse))];
    best = std::max(best, size);
  } else if (!(smallest_failed_ <= size)) {
    smallest_failed_ = size;
  }
  char text[200];
  const int n = std::snprintf(text, sizeof text, "push %d: %.2f N s towards (%.2f, %.2f, %.2f): ", window_.push + 1,
                              size, p.impulse.x() / std::max(size, 1e-12), p.impulse.y() / std::max(size, 1e-12),
                              p.impulse.z() / std::max(size, 1e-12));
  const std::size_t at = static_cast<std::size_t>(std::max(n, 0));
  if (down) {
    // Down since an earlier push: the simulation of a robot on the ground (its
    // joints whipped at the torque limits) says nothing, and may diverge: no slip.
    std::snprintf(text + at, sizeof text - at, "not survived: down since push %d", down_since_ + 1);
  } else {
    std::snprintf(text + at, sizeof text - at, "%s%s%s%s (slip %.4f m)", ok ? "survived" : "not survived:",
                  fell ? " fell" : "", slipped ? " foot slipped" : "", window_.failed_step ? " failed step" : "",
                  window_.slip);
  }
  if (fell && down_since_ < 0) down_since_ = window_.push;
  events_.push_back({p.at, text});
  window_.push = -1;
}

void PushProbe::recordStep(const ProbeInstant& now, double* row) {
  row[fx_col_] = force_.x(), row[fy_col_] = force_.y(), row[fz_col_] = force_.z();
  const RobotState& state = *now.state;
  if (first_) base_height0_ = floating_ ? state.q[2] : 0.0, first_ = false;
  forwardKinematics(model_, kin_, state.q);
  const int n = static_cast<int>(pushes_.pushes.size());
  if (window_.push >= 0 && now.t >= pushes_.pushes[static_cast<std::size_t>(window_.push)].at + pushes_.window)
    closeWindow();
  if (next_ < n && now.t >= pushes_.pushes[static_cast<std::size_t>(next_)].at) {
    closeWindow();
    openWindow(next_++, state);
  }
  if (window_.push < 0) return;
  if (floating_) window_.min_base_height = std::min(window_.min_base_height, state.q[2]);
  window_.failed_step = window_.failed_step || !isSolved(now.command->status);
  for (std::size_t f = 0; f < feet_.size(); ++f)
    window_.slip = std::max(window_.slip, (footPosition(static_cast<int>(f)) - window_.feet_at_push[f]).head<2>().norm());
}

void PushProbe::finish(SimulationLog&, RunMetrics& m) {
  closeWindow();
  m.has_pushes = true;
  m.pushes_judged = judged_;
  m.pushes_survived = survived_;
  m.push_largest_survived = largest_survived_;
  m.push_smallest_failed = smallest_failed_;
}

}  // namespace hierarch::sandbox
