// Posture task on a subset of joints: qdd_j = qdd_ref + Kp (q_ref - q) + Kd (v_ref - v).
//
// YAML: joints: [names] (default: every actuated joint, in model order),
//       target: one value per joint (default: the neutral configuration),
//       or `hold`: the configuration of the first update (e.g. the
//       controller's initial_state);
//       kp, kd, ki: a scalar, one value per joint, or a map from joint names
//       to gains with an optional `default` (e.g. {default: 40, r_wrist_prosup: 2}).
#include "hierarch/model/configuration.hpp"
#include "hierarch/model/model_error.hpp"
#include "task_factories.hpp"

namespace hierarch::tasks {
namespace {

std::vector<int> jointBodies(const TaskSetup& setup) {
  const Model& model = setup.model;
  std::vector<int> bodies;
  if (!setup.config.has("joints")) {
    for (int i = 0; i < model.numBodies(); ++i)
      if (model.bodies[i].nv == 1) bodies.push_back(i);
    return bodies;
  }
  const YAML::Node names = setup.config.child("joints").yaml();
  if (!names.IsSequence() || names.size() == 0) setup.config.failAt("joints", "expected a non-empty list of joint names");
  for (const YAML::Node& n : names) {
    try {
      bodies.push_back(model.jointBodyIndex(n.as<std::string>()));
    } catch (const ModelError& e) {
      setup.config.failAt("joints", e.what());
    }
  }
  return bodies;
}

/// A gain given as {joint: value, default: value} (MotionTask leaves it to us).
bool isGainMap(const ConfigNode& c, const std::string& key) { return c.has(key) && c.child(key).isMap(); }

/// The joints not in the map take `default`, else `fallback`.
VectorX gainMap(const TaskSetup& setup, const std::vector<int>& bodies, const std::string& key, const VectorX& fallback) {
  const ConfigNode map = setup.config.child(key);
  const int n = static_cast<int>(bodies.size());
  VectorX out = fallback;
  if (map.has("default")) {
    const double d = map.get<double>("default");
    if (!(d >= 0.0)) map.failAt("default", "gains must be non-negative");
    out.setConstant(d);
  }
  for (const auto& kv : map.yaml()) {
    const std::string joint = kv.first.as<std::string>();
    if (joint == "default") continue;
    int k = 0;
    while (k < n && setup.model.bodies[bodies[k]].joint_name != joint) ++k;
    if (k == n) map.failAt(joint, "joint '" + joint + "' is not one of this posture task's joints");
    const double g = map.get<double>(joint);
    if (!(g >= 0.0)) map.failAt(joint, "gains must be non-negative");
    out[k] = g;
  }
  map.checkNoUnknownKeys();
  return out;
}

class PostureTask final : public MotionTask {
 public:
  PostureTask(const TaskSetup& setup, std::vector<int> bodies)
      : MotionTask(setup, static_cast<int>(bodies.size()), /*gain_maps=*/true), bodies_(std::move(bodies)) {
    const int n = static_cast<int>(bodies_.size());
    if (isGainMap(setup.config, "kp") || isGainMap(setup.config, "kd")) {
      const VectorX kp = isGainMap(setup.config, "kp") ? gainMap(setup, bodies_, "kp", this->kp()) : VectorX(this->kp());
      const VectorX critical = 2.0 * kp.cwiseSqrt();
      const VectorX kd = isGainMap(setup.config, "kd")   ? gainMap(setup, bodies_, "kd", critical)
                         : setup.config.has("kd") ? VectorX(this->kd())
                                                  : critical;
      setGains(kp, kd);
    }
    if (isGainMap(setup.config, "ki")) setup.config.failAt("ki", "a per-joint map is not supported for ki");
    target_ = VectorX(n);
    const VectorX neutral = neutralConfiguration(setup.model);
    for (int k = 0; k < n; ++k) target_[k] = neutral[setup.model.bodies[bodies_[k]].idx_q];
    const YAML::Node t = setup.config.has("target") ? setup.config.child("target").yaml() : YAML::Node();
    if (t.IsScalar() && t.as<std::string>() == "hold")
      hold_ = true;
    else if (setup.config.has("target") && !setTarget(setup.config.vector("target", n)))
      setup.config.failAt("target", "entries must be finite");
  }

  const char* type() const override { return "posture"; }
  int targetSize() const override { return static_cast<int>(bodies_.size()); }
  bool setTarget(const Eigen::Ref<const VectorX>& t) override {
    if (t.size() != targetSize() || !t.allFinite()) return false;
    target_ = t;
    hold_ = false;
    return true;
  }
  VectorX target() const override { return target_; }

 protected:
  void evaluate(const ControlContext& ctx, Eigen::Ref<MatrixX> jacobian, Eigen::Ref<VectorX> drift,
                Eigen::Ref<VectorX> error) override {
    jacobian.setZero();
    drift.setZero();
    if (hold_) {
      for (int k = 0; k < static_cast<int>(bodies_.size()); ++k) target_[k] = ctx.state.q[ctx.model.bodies[bodies_[k]].idx_q];
      hold_ = false;
    }
    for (int k = 0; k < static_cast<int>(bodies_.size()); ++k) {
      const Body& b = ctx.model.bodies[bodies_[k]];
      jacobian(k, b.idx_v) = 1.0;
      error[k] = target_[k] - ctx.state.q[b.idx_q];
    }
  }

 private:
  std::vector<int> bodies_;
  VectorX target_;
  bool hold_ = false;  ///< take the target from the first update
};

}  // namespace

std::unique_ptr<Task> makePostureTask(const TaskSetup& setup) {
  return std::make_unique<PostureTask>(setup, jointBodies(setup));
}

}  // namespace hierarch::tasks
