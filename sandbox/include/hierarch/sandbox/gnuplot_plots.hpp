#pragma once
// PNG plots of a run, drawn by gnuplot from DIR/log.csv with a generated
// script DIR/plots.gp. Without gnuplot on the PATH nothing is drawn and a
// warning is returned: plotting never fails a run.
#include <string>
#include <vector>

#include "hierarch/sandbox/simulation_log.hpp"
#include "hierarch/spatial/spatial_vector.hpp"

namespace hierarch::sandbox {

struct PlotRequest {
  std::string directory;  ///< Holds log.csv; the PNGs and plots.gp go there.
  std::string title;
  const SimulationLog* log = nullptr;
  std::vector<int> task_errors, alphas, velocities, torques;  ///< column indices
  VectorX velocity_limit, torque_limit;  ///< per plotted joint (inf: none)
  int ee_x = -1, ee_z = -1;
  std::string ee_frame;
  int distance = -1;
  double min_distance = 0.0;
  int contact_force = -1;
  int estimated_force = -1, bullet_force = -1;  ///< first of 3 columns (world x, y, z), -1: none
  double force_reference = 0.0;
  int jerk_integral = -1;
  int status_ok = -1;  ///< 0 where the step was not solved as posed: marked on the task errors
  std::vector<int> positions;                 ///< joint positions
  VectorX position_lower, position_upper;     ///< their URDF limits (inf: none)
  // Force tasks: measured force and reference per task, the alphas of their
  // pairs that change (wrench tasks have none: then the alpha_ii that change,
  // the tasks inserted and deleted around the contacts), and the panel's title.
  std::vector<int> task_forces, task_force_references, force_alphas;
  std::string force_alphas_title = "alphas of the force tasks that change";
  bool ghc = false;  ///< whether the run has alphas at all
  // Balancing: CoM (y) against its reference, |tau|, per foot CoP y and M_x.
  int com_y = -1, com_ref_y = -1, tau_norm = -1;
  std::vector<int> cop_y, moment_x;
  // Arm force regulation: Bullet's normal force per arm and its set value.
  std::vector<int> arm_forces;
  std::vector<double> arm_force_values;
  // Several estimated contacts: first of 3 columns each (estimated, Bullet).
  std::vector<int> estimated_forces, bullet_forces;
};

struct PlotResult {
  std::vector<std::string> files;
  std::string warning;  ///< Non-empty when plots were skipped or gnuplot failed.
};

PlotResult drawPlots(const PlotRequest& request);

}  // namespace hierarch::sandbox
