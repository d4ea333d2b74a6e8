#pragma once
// The summary of a closed-loop run (DIR/metrics.json): each probe of the run
// (probes/probe.hpp) writes its own keys at the end of the run.
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "hierarch/sandbox/scenario_director.hpp"
#include "hierarch/spatial/spatial_vector.hpp"

namespace hierarch::sandbox {

struct PhaseMetrics {
  PhaseRecord phase;
  /// Task -> mean error norm over the last 10% of the phase.
  std::vector<std::pair<std::string, double>> steady_state_error;
};

struct RunMetrics {
  std::string scenario, solver;
  double sim_time = 0.0, wall_time = 0.0;
  double mean_step_time_us = 0.0, max_step_time_us = 0.0;
  double p99_step_time_us = 0.0;  ///< 99th percentile (nearest rank) of the step times
  int max_qp_iterations = 0;      ///< the most QP iterations of one Controller::update
  double min_obstacle_distance = std::numeric_limits<double>::quiet_NaN();  ///< NaN (null) without an obstacle
  double max_abs_joint_velocity = 0.0;
  double max_torque_violation = 0.0;
  /// Largest excursion of a joint beyond its URDF position limits (rad or m;
  /// 0 inside them). The sandbox's end stops hold the joints near them.
  double max_position_violation = 0.0;
  /// Control steps not solved as posed; of them, those solved relaxed
  /// (status `relaxed`) and those that got the fallback command.
  int failed_steps = 0, relaxed_steps = 0, fallback_steps = 0;
  // Pushes (`pushes:`): how many were judged and survived, the largest
  // impulse survived per direction (8 sectors of 45 degrees from +x,
  // counter-clockwise; 0 when none survived there), the smallest not survived
  // (NaN: none).
  bool has_pushes = false;
  int pushes_judged = 0, pushes_survived = 0;
  std::vector<double> push_largest_survived;
  double push_smallest_failed = std::numeric_limits<double>::quiet_NaN();
  double integrated_jerk_total = 0.0;
  double contact_force_rms_error = std::numeric_limits<double>::quiet_NaN();  ///< NaN (null) without a force reference
  /// With `wrench_estimation`: rms |estimated - Bullet| contact force (N) over
  /// the periods in contact from `settle` s after the first contact; the key is
  /// in metrics.json only then.
  bool has_wrench_estimation = false;
  double wrench_estimation_rms_error = 0.0;
  /// The list form: the rms per contact frame (written as
  /// wrench_estimation_rms_error_per_contact; the overall key pools them).
  std::vector<std::pair<std::string, double>> wrench_estimation_per_contact;
  /// With `arm_force_regulation`: rms of Bullet's normal force - set value (N),
  /// pooled over the arms and per arm frame.
  bool has_arm_forces = false;
  double arm_force_rms_error = 0.0;
  std::vector<std::pair<std::string, double>> arm_force_per_contact;
  std::vector<PhaseMetrics> phases;
  /// With `force_tasks` (ForceTaskFeedback): rms of F - F_ref over the steady
  /// periods, max |F - F_ref| over the settling ones (N), steady time (s).
  bool has_force_tasks = false;
  double force_rms_error = 0.0, force_peak_error_after_transition = 0.0, force_steady_time = 0.0;
  // Balancing (scenarios with `feet:`; the keys are written only then).
  bool has_feet = false;
  double com_rms_error = 0.0;          ///< rms of |CoM task error| (m)
  double min_cop_margin = 0.0;         ///< min over time and feet of the Bullet CoP's distance to the sole border (m)
  double max_foot_slip = 0.0;          ///< max horizontal displacement of a sole from its initial pose (m)
  bool fell = false;                   ///< the base dropped by more than 0.2 m
  double mean_torque_norm = 0.0, max_torque_norm = 0.0;  ///< |tau| (N m)
  double max_abs_foot_moment_x = 0.0;  ///< max |M_x| of the controller's sole wrenches (N m)
};

/// The JSON of metrics.json (exactly the documented keys).
std::string metricsJson(const RunMetrics& metrics);

}  // namespace hierarch::sandbox
