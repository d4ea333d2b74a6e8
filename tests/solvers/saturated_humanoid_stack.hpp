#pragma once
// The HQP stack that saturates its bounds on the floating humanoid32, shared by
// bench/hqp_warm_benchmarks.cpp (HqpWarm/humanoid32/{free,feet,unbounded}) and
// tests/solvers/hqp_warm_levels_test.cpp: 4 Cartesian position tasks (seeded
// random targets and gains, each its own level) and the posture; torque limits
// and one-period joint-velocity limits (limit 0.55 rad/s, period 0.02 s:
// bounds on q'' that 20-30 joints reach), optionally both feet in contact
// with friction cones, or no limit at all; and a trajectory of neighbouring
// states (q advanced by v dt, v by a small smooth change, dt 1 ms).
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"

namespace hierarch::test {

enum class SaturatedCase { Free, Feet, Unbounded };

/// `urdf`: humanoid32's path; `qp_node`: a `qp:` line ("" for the default backend);
/// `hqp_options`: the solver's `hqp:` block, e.g. "{trace: FILE}" ("" for none).
inline std::unique_ptr<Controller> saturatedHumanoid(const std::string& urdf, SaturatedCase which,
                                                     const std::string& qp_node = "",
                                                     const std::string& hqp_options = "") {
  std::mt19937 rng(2026);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  const char* frames[] = {"l_hand", "r_hand", "head", "l_forearm"};
  std::ostringstream y;
  y << "robot: {urdf: " << urdf << ", base: floating}\n"
    << "initial_state: {base_pose: [0, 0, 0.62, 0, 0, 0, 1]}\ncontrol_period: 0.02\ntasks:\n";
  for (int k = 0; k < 4; ++k)
    y << "  - {name: t" << k << ", type: cartesian, frame: " << frames[k] << ", mode: position, target: [" << U(-0.4, 0.4)
      << ", " << U(-0.4, 0.4) << ", " << U(0.3, 1.0) << "], kp: " << U(10, 100) << ", kd: 10}\n";
  y << "  - {name: posture, type: posture, kp: 30, kd: 10}\n"
    << "constraints:\n  - {name: dynamics, type: equation-of-motion}\n";
  if (which != SaturatedCase::Unbounded)
    y << "  - {name: torques, type: torque-limits}\n"
      << "  - {name: velocities, type: joint-velocity-limits, limit: 0.55}\n";
  if (which == SaturatedCase::Feet)
    y << "  - {name: lf, type: contact, frame: l_sole, contact_type: planar}\n"
         "  - {name: rf, type: contact, frame: r_sole, contact_type: planar}\n"
         "  - {name: lf_cone, type: friction-cone, contact: lf, mu: 0.5}\n"
         "  - {name: rf_cone, type: friction-cone, contact: rf, mu: 0.5}\n";
  y << "levels: [[t0], [t1], [t2], [t3], [posture]]\nsolver: {type: hqp"
    << (hqp_options.empty() ? "" : ", hqp: " + hqp_options) << "}\n" << qp_node;
  return Controller::fromConfig(ConfigNode::loadString(y.str(), "hqp_warm.yaml"));
}

/// `count` neighbouring states from c's initial state (seeded).
inline std::vector<RobotState> neighbouringStates(const Controller& c, int count) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotState s = c.initialState();
  for (int k = 7; k < c.model().nq; ++k) s.q[k] += 0.3 * u(rng);
  for (int k = 0; k < c.model().nv; ++k) s.v[k] = 0.4 * u(rng);
  const VectorX drift = VectorX::NullaryExpr(c.model().nv, [&] { return 0.05 * u(rng); });
  std::vector<RobotState> states;
  for (int i = 0; i < count; ++i) {
    states.push_back(s);
    integrate(c.model(), s.q, s.v, 1e-3, s.q);
    s.v += 1e-3 * drift;
  }
  return states;
}

}  // namespace hierarch::test
