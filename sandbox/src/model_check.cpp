#include "hierarch/sandbox/model_check.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <random>

#include "hierarch/model.hpp"
#include "hierarch/sandbox/bullet_dynamics_oracle.hpp"
#include "hierarch/spatial/lie_group.hpp"

namespace hierarch::sandbox {
namespace {

constexpr double kStep = 1e-6;  // central-difference step

template <typename A, typename B>
double relativeError(const A& ours, const B& reference) {
  const double scale = std::max(reference.cwiseAbs().maxCoeff(), 1e-9);
  return (ours - reference).cwiseAbs().maxCoeff() / scale;
}

VectorX randomVector(int n, double amplitude, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  VectorX x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

VectorX displaced(const Model& model, const VectorX& q, const VectorX& direction, double step) {
  VectorX out(model.nq);
  integrate(model, q, direction, step, out);
  return out;
}

/// Finite-difference Jacobian of every frame (both references) and of the CoM.
struct FiniteDifferenceJacobians {
  std::vector<Matrix6X> local, world_aligned;
  Matrix3X com;
};

FiniteDifferenceJacobians finiteDifferenceJacobians(const Model& model, Data& data, const VectorX& q) {
  FiniteDifferenceJacobians fd;
  fd.local.assign(model.frames.size(), Matrix6X::Zero(6, model.nv));
  fd.world_aligned.assign(model.frames.size(), Matrix6X::Zero(6, model.nv));
  fd.com = Matrix3X::Zero(3, model.nv);
  forwardKinematics(model, data, q);
  const std::vector<Transform> nominal = data.oMf;
  for (int k = 0; k < model.nv; ++k) {
    const VectorX e = VectorX::Unit(model.nv, k);
    const VectorX qp = displaced(model, q, e, kStep), qm = displaced(model, q, e, -kStep);
    const Vector3 cp = centerOfMass(model, data, qp);
    const std::vector<Transform> plus = data.oMf;
    const Vector3 cm = centerOfMass(model, data, qm);
    const std::vector<Transform>& minus = data.oMf;
    fd.com.col(k) = (cp - cm) / (2 * kStep);
    for (int f = 0; f < model.numFrames(); ++f) {
      const Vector3 dp = (plus[f].translation - minus[f].translation) / (2 * kStep);
      const Vector3 w_world = log3(plus[f].rotation * minus[f].rotation.transpose()) / (2 * kStep);
      const Vector3 w_local = log3(minus[f].rotation.transpose() * plus[f].rotation) / (2 * kStep);
      fd.world_aligned[f].col(k) << dp, w_world;
      fd.local[f].col(k) << nominal[f].rotation.transpose() * dp, w_local;
    }
  }
  return fd;
}

struct JacobianTimesVelocity {
  std::vector<Vector6> local, world_aligned;
  Vector3 com;
  Vector6 centroidal;
};

JacobianTimesVelocity jacobiansTimes(const Model& model, Data& data, const VectorX& q, const VectorX& v) {
  JacobianTimesVelocity out;
  Matrix6X j(6, model.nv);
  computeJointJacobians(model, data, q);
  for (int f = 0; f < model.numFrames(); ++f) {
    frameJacobian(model, data, f, ReferenceFrame::Local, j);
    out.local.push_back(j * v);
    frameJacobian(model, data, f, ReferenceFrame::LocalWorldAligned, j);
    out.world_aligned.push_back(j * v);
  }
  out.com = jacobianCenterOfMass(model, data, q) * v;
  out.centroidal = centroidalMomentumMatrix(model, data, q) * v;
  return out;
}

}  // namespace

std::map<std::string, std::pair<double, double>> ModelCheckReport::table() const {
  return {{"mass_matrix", {mass_matrix, oracle_tolerance}},
          {"bias", {bias, oracle_tolerance}},
          {"forward_dynamics", {forward_dynamics, oracle_tolerance}},
          {"inverse_dynamics", {inverse_dynamics, oracle_tolerance}},
          {"jacobian_fd", {jacobian_fd, fd_tolerance}},
          {"com_jacobian_fd", {com_jacobian_fd, fd_tolerance}},
          {"centroidal_fd", {centroidal_fd, fd_tolerance}},
          {"kinetic_energy", {kinetic_energy, oracle_tolerance}}};
}

ModelCheckReport runModelCheck(const std::string& urdf_path, const ModelCheckOptions& options) {
  UrdfModelOptions model_options;
  model_options.base = options.base;
  model_options.mimic_joints = options.mimic_joints;
  const Model model = buildModelFromUrdfFile(urdf_path, model_options);
  Data data(model);
  BulletDynamicsOracle oracle(model, urdf_path);
  std::mt19937 rng(options.seed);

  ModelCheckReport report;
  report.urdf = urdf_path;
  report.model_name = model.name;
  report.floating_base = model.base == BaseType::Floating;
  report.nq = model.nq;
  report.nv = model.nv;
  report.frames = model.numFrames();
  report.samples = options.samples;
  report.mass = model.totalMass();
  report.oracle_tolerance = options.oracle_tolerance;
  report.fd_tolerance = options.fd_tolerance;
  report.min_mass_eigenvalue = std::numeric_limits<double>::infinity();

  Matrix6X j(6, model.nv);
  for (int s = 0; s < options.samples; ++s) {
    const VectorX q = randomConfiguration(model, rng);
    const VectorX v = randomVector(model.nv, 2.0, rng);
    const VectorX qdd = randomVector(model.nv, 5.0, rng);
    VectorX tau = randomVector(model.nv, 5.0, rng);
    if (model.base == BaseType::Floating) tau.head<6>().setZero();

    // --- Bullet oracle -------------------------------------------------------
    const MatrixX& m = crba(model, data, q);
    const MatrixX m_ref = oracle.massMatrix(q);
    report.mass_matrix = std::max(report.mass_matrix, relativeError(m, m_ref));
    const VectorX h = nonLinearEffects(model, data, q, v);
    const VectorX h_ref = oracle.nonLinearEffects(q, v, m_ref);
    report.bias = std::max(report.bias, relativeError(h, h_ref));
    forwardDynamics(model, data, q, v, tau);
    report.forward_dynamics =
        std::max(report.forward_dynamics, relativeError(data.ddq, oracle.forwardDynamics(q, v, tau, true)));
    // Inverse dynamics: the generalised forces that make Bullet produce qdd_b.
    const VectorX qdd_bullet = oracle.forwardDynamics(q, v, tau, true);
    report.inverse_dynamics =
        std::max(report.inverse_dynamics, relativeError(rnea(model, data, q, v, qdd_bullet), tau));
    report.inverse_dynamics =
        std::max(report.inverse_dynamics, relativeError(rnea(model, data, q, v, qdd), VectorX(m_ref * qdd + h_ref)));

    // --- Symmetry, definiteness, energy --------------------------------------
    const MatrixX m_copy = crba(model, data, q);
    report.mass_matrix = std::max(report.mass_matrix, relativeError(m_copy, MatrixX(m_copy.transpose())));
    const Eigen::SelfAdjointEigenSolver<MatrixX> eig(m_copy, Eigen::EigenvaluesOnly);
    report.min_mass_eigenvalue = std::min(report.min_mass_eigenvalue, eig.eigenvalues().minCoeff());
    const double energy = 0.5 * v.dot(m_copy * v);
    const double link_energy = kineticEnergy(model, data, q, v);
    report.kinetic_energy = std::max(report.kinetic_energy,
                                     std::abs(energy - link_energy) / std::max(link_energy, 1e-12));

    // --- Finite differences: Jacobians ---------------------------------------
    const FiniteDifferenceJacobians fd = finiteDifferenceJacobians(model, data, q);
    computeJointJacobians(model, data, q);
    for (int f = 0; f < model.numFrames(); ++f) {
      frameJacobian(model, data, f, ReferenceFrame::Local, j);
      report.jacobian_fd = std::max(report.jacobian_fd, relativeError(j, fd.local[f]));
      frameJacobian(model, data, f, ReferenceFrame::LocalWorldAligned, j);
      report.jacobian_fd = std::max(report.jacobian_fd, relativeError(j, fd.world_aligned[f]));
    }
    report.com_jacobian_fd =
        std::max(report.com_jacobian_fd, relativeError(jacobianCenterOfMass(model, data, q), fd.com));

    // --- Finite differences: drifts d/dt (J(q(t)) v) along q(t) = q (+) v t ----
    const JacobianTimesVelocity plus = jacobiansTimes(model, data, displaced(model, q, v, kStep), v);
    const JacobianTimesVelocity minus = jacobiansTimes(model, data, displaced(model, q, v, -kStep), v);
    forwardKinematicsZeroAcceleration(model, data, q, v);
    // Stacked over all frames: a frame at rest has no drift of its own scale.
    const int nf = model.numFrames();
    VectorX drift(12 * nf), drift_fd(12 * nf);
    for (int f = 0; f < nf; ++f) {
      drift.segment<6>(12 * f) = frameAccelerationDrift(model, data, f, ReferenceFrame::Local);
      drift.segment<6>(12 * f + 6) = frameAccelerationDrift(model, data, f, ReferenceFrame::LocalWorldAligned);
      drift_fd.segment<6>(12 * f) = (plus.local[f] - minus.local[f]) / (2 * kStep);
      drift_fd.segment<6>(12 * f + 6) = (plus.world_aligned[f] - minus.world_aligned[f]) / (2 * kStep);
    }
    report.jacobian_fd = std::max(report.jacobian_fd, relativeError(drift, drift_fd));
    const Vector3 com_drift_fd = (plus.com - minus.com) / (2 * kStep);
    report.com_jacobian_fd =
        std::max(report.com_jacobian_fd, relativeError(centerOfMassDrift(model, data, q, v), com_drift_fd));
    const Vector6 centroidal_drift_fd = (plus.centroidal - minus.centroidal) / (2 * kStep);
    report.centroidal_fd = std::max(report.centroidal_fd,
                                    relativeError(centroidalMomentumDrift(model, data, q, v), centroidal_drift_fd));

    // --- Centroidal map identities -------------------------------------------
    const Matrix6X ag = centroidalMomentumMatrix(model, data, q);
    report.centroidal_fd = std::max(report.centroidal_fd,
                                    relativeError(ag.topRows<3>(), Matrix3X(model.totalMass() * fd.com)));
    report.centroidal_fd =
        std::max(report.centroidal_fd, relativeError(Vector6(ag * v), centroidalMomentum(model, data, q, v)));
    if (model.base == BaseType::Floating) {
      // Orin et al.: the base rows of M are the system momentum at the base
      // origin (base axes); moved to the CoM (world axes) they are A_G.
      const Transform base = basePose(model, q);
      const Vector3 c = centerOfMass(model, data, q) - base.translation;
      Matrix6X ag_from_m(6, model.nv);
      ag_from_m.topRows<3>() = base.rotation * m_copy.topRows<3>();
      ag_from_m.bottomRows<3>() = base.rotation * m_copy.middleRows<3>(3) - skew(c) * ag_from_m.topRows<3>();
      report.centroidal_fd = std::max(report.centroidal_fd, relativeError(ag, ag_from_m));
    }
  }
  report.pass = report.min_mass_eigenvalue > 0.0;
  for (const auto& [name, check] : report.table())
    if (!(check.first <= check.second)) report.pass = false;
  return report;
}

}  // namespace hierarch::sandbox
