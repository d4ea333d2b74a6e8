#pragma once
// The summary of a closed-loop run (DIR/metrics.json): computed after the run
// from the log, except the controller timings that the loop measures.
#include <map>
#include <string>
#include <vector>

#include "hierarch/sandbox/scenario_director.hpp"
#include "hierarch/sandbox/simulation_log.hpp"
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
  double min_obstacle_distance = 0.0;  ///< NaN (null) without an obstacle
  double max_abs_joint_velocity = 0.0;
  double max_torque_violation = 0.0;
  double integrated_jerk_total = 0.0;
  double contact_force_rms_error = 0.0;  ///< NaN (null) without a force reference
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

/// What the metrics read from the log: the column indices and the bounds.
struct MetricsColumns {
  int time = -1;
  std::vector<int> v, tau;    ///< actuated joint velocities and torques
  VectorX torque_limit;       ///< per actuated joint (inf: none)
  std::vector<std::pair<std::string, int>> task_errors;  ///< task name, column
  int distance = -1;          ///< -1: no obstacle
  int contact_force = -1;     ///< -1: no force reference
  double force_reference = 0.0;
  double force_settle = 0.0;  ///< s after the first contact before the force error counts
  int jerk = -1, jerk_integral = -1;
  int estimated_force = -1, bullet_force = -1;  ///< first of 3 columns (x, y, z world), -1: none
  double estimation_settle = 0.0;  ///< columns this function fills
};

/// Fills the jerk columns of the log and computes every metric but the names and timings.
void computeRunMetrics(SimulationLog& log, const MetricsColumns& columns, const std::vector<PhaseRecord>& phases,
                       double dt, RunMetrics& metrics);

/// The JSON of metrics.json (exactly the documented keys).
std::string metricsJson(const RunMetrics& metrics);

}  // namespace hierarch::sandbox
