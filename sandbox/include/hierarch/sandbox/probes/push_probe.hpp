#pragma once
// Pushes (the scenario's `pushes:` section, push_sequence.hpp): applies each
// push to Bullet during its duration (log columns push_fx, push_fy, push_fz),
// and judges it over its window: survived unless the base fell below
// fall_height x its initial height, a step was not solved as posed, or a
// foot (the scenario's `feet:`) slipped more than max_slip from where it was
// at the push. Metrics: the pushes survived, and per direction (8 sectors of
// 45 degrees, +x first, counter-clockwise) the largest impulse survived;
// events.csv gets one line per push with its outcome.
#include <memory>
#include <string>
#include <vector>

#include "hierarch/model/data.hpp"
#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/probes/probe.hpp"
#include "hierarch/sandbox/probes/scene_lookup.hpp"
#include "hierarch/sandbox/scenario.hpp"

namespace hierarch::sandbox {

class PushProbe : public Probe {
 public:
  /// nullptr when the scenario has no pushes. ConfigError for an unknown frame.
  static std::unique_ptr<PushProbe> create(const Scenario& scenario, const Controller& controller,
                                           SimulationWorld& world, const SceneLookup& scene, SimulationLog& log);
  void beforeUpdate(double t) override;
  void recordStep(const ProbeInstant& now, double* row) override;
  void finish(SimulationLog& log, RunMetrics& metrics) override;
  const std::vector<EventRecord>* events() const override { return &events_; }

 private:
  PushProbe(const Scenario& scenario, const Controller& controller, SimulationWorld& world, int link,
            SimulationLog& log);
  struct Window {
    int push = -1;  ///< index in pushes_.pushes; -1: none open
    double slip = 0.0, min_base_height = 0.0;
    bool failed_step = false;
    std::vector<Vector3> feet_at_push;
  };
  void openWindow(int push, const RobotState& state);
  void closeWindow();
  const Vector3& footPosition(int foot) const;  ///< after forwardKinematics of the state

  PushSequence pushes_;
  const Model& model_;
  SimulationWorld& world_;
  int link_;
  Data kin_;
  std::vector<int> feet_;  ///< model frames
  int fx_col_, fy_col_, fz_col_;
  int next_ = 0;            ///< next push to open
  std::size_t first_active_ = 0;  ///< first push not over (beforeUpdate)
  Vector3 force_ = Vector3::Zero();
  double base_height0_ = 0.0;
  bool floating_ = false, first_ = true;
  Window window_;
  int survived_ = 0, judged_ = 0;
  int down_since_ = -1;  ///< the first push after which the robot was down (fell), -1: none
  std::vector<double> largest_survived_;  ///< per sector
  double smallest_failed_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<EventRecord> events_;
};

}  // namespace hierarch::sandbox
