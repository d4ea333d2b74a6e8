#pragma once
// Verifies Hierarch's rigid-body algorithms on any URDF against two
// independent references: Bullet's articulated-body algorithm (mass matrix,
// nonlinear effects, forward and inverse dynamics) and central finite
// differences along q (+) e dt (Jacobians, drifts, CoM, centroidal map), plus
// the energy identity 1/2 v^T M v = sum of link kinetic energies.
#include <map>
#include <string>

#include "hierarch/model/urdf_model_builder.hpp"

namespace hierarch::sandbox {

struct ModelCheckOptions {
  UrdfModelOptions::Base base = UrdfModelOptions::Base::Auto;
  /// <mimic> joints: refused by default; Independent checks them as the
  /// independent joints Bullet's importer makes of them too.
  UrdfModelOptions::MimicJoints mimic_joints = UrdfModelOptions::MimicJoints::Reject;
  int samples = 100;
  unsigned seed = 1;
  double oracle_tolerance = 1e-8;  ///< Against Bullet, normwise relative.
  double fd_tolerance = 1e-6;      ///< Against finite differences, normwise relative.
};

/// Each error is normwise relative: max |ours - reference| / max |reference|,
/// the worst over all samples (and frames, for the frame quantities).
struct ModelCheckReport {
  std::string urdf;
  std::string model_name;
  bool floating_base = false;
  int nq = 0, nv = 0, frames = 0, samples = 0;
  double mass = 0.0;
  double oracle_tolerance = 0.0, fd_tolerance = 0.0;
  // Against Bullet.
  double mass_matrix = 0.0, bias = 0.0, forward_dynamics = 0.0, inverse_dynamics = 0.0;
  // Against finite differences / identities.
  double jacobian_fd = 0.0;       ///< Frame Jacobians (local and world-aligned) and drifts.
  double com_jacobian_fd = 0.0;   ///< CoM Jacobian and CoM drift.
  double centroidal_fd = 0.0;     ///< A_G: drift, linear rows, momentum identity, base rows of M.
  double kinetic_energy = 0.0;    ///< 1/2 v^T M v against the sum of link energies.
  double min_mass_eigenvalue = 0.0;
  bool pass = false;

  /// Name -> (error, tolerance) of every check, for printing.
  std::map<std::string, std::pair<double, double>> table() const;
};

/// Throws hierarch::ModelError for a URDF that cannot be loaded.
ModelCheckReport runModelCheck(const std::string& urdf_path, const ModelCheckOptions& options);

}  // namespace hierarch::sandbox
