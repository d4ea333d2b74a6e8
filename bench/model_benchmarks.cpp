// Rigid-body algorithms on the project's models, named Algorithm/robot. Run:
//   build/bin/hierarch-bench --benchmark_repetitions=10
//     --benchmark_report_aggregates_only=true --benchmark_format=json
// Models are read from sandbox/models, or from $HIERARCH_MODELS_DIR. The iCub
// rows (the real robot iCubGenova04, ../shared/models/icub_genova04) are
// registered only when that file is present.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <random>

#include "hierarch/model.hpp"

namespace hierarch {
namespace {

struct Robot {
  const char* name;
  std::string urdf;
  std::vector<const char*> frames;  ///< The six operational frames of a control problem.
};

std::string projectModel(const std::string& name) {
  const char* dir = std::getenv("HIERARCH_MODELS_DIR");
  return std::string(dir != nullptr ? dir : HIERARCH_MODELS_DIR) + "/" + name + ".urdf";
}

const std::vector<const char*> kHumanoidFrames = {"l_hand", "r_hand", "l_sole", "r_sole", "head", "l_forearm"};

const Robot kRobots[] = {
    {"kuka_lwr4", projectModel("kuka_lwr4"),
     {"lwr_ee", "lwr_elbow", "lwr_link_2", "lwr_link_4", "lwr_link_6", "lwr_link_7"}},
    {"humanoid32", projectModel("humanoid32"), kHumanoidFrames},
    {"iCub", HIERARCH_SHARED_MODELS_DIR "/icub_genova04/model.urdf", kHumanoidFrames},
};

struct Workspace {
  explicit Workspace(const Robot& robot) : model(buildModelFromUrdfFile(robot.urdf)), data(model), jacobian(6, model.nv) {
    std::mt19937 rng(42);
    q = randomConfiguration(model, rng);
    v = VectorX::Constant(model.nv, 0.4);
    a = VectorX::Constant(model.nv, -0.3);
    for (const char* f : robot.frames) frames.push_back(model.frameIndex(f));
  }
  Model model;
  Data data;
  VectorX q, v, a;
  Matrix6X jacobian;
  std::vector<int> frames;
};

void sixJacobians(Workspace& w) {
  computeJointJacobians(w.model, w.data, w.q);
  for (const int f : w.frames) frameJacobian(w.model, w.data, f, ReferenceFrame::LocalWorldAligned, w.jacobian);
}

void BM_Crba(benchmark::State& state, const Robot& robot) {
  Workspace w(robot);
  for (auto _ : state) benchmark::DoNotOptimize(crba(w.model, w.data, w.q).data());
}

void BM_Rnea(benchmark::State& state, const Robot& robot) {
  Workspace w(robot);
  for (auto _ : state) benchmark::DoNotOptimize(rnea(w.model, w.data, w.q, w.v, w.a).data());
}

void BM_ForwardKinematicsSixJacobians(benchmark::State& state, const Robot& robot) {
  Workspace w(robot);
  for (auto _ : state) {
    sixJacobians(w);
    benchmark::DoNotOptimize(w.jacobian.data());
  }
}

void BM_CentroidalMap(benchmark::State& state, const Robot& robot) {
  Workspace w(robot);
  for (auto _ : state) benchmark::DoNotOptimize(centroidalMomentumMatrix(w.model, w.data, w.q).data());
}

/// CRBA + RNEA + the LTL factorisation (before issue #17: a dense LLT).
void BM_ForwardDynamics(benchmark::State& state, const Robot& robot) {
  Workspace w(robot);
  for (auto _ : state) {
    forwardDynamics(w.model, w.data, w.q, w.v, w.a);
    benchmark::DoNotOptimize(w.data.ddq.data());
  }
}

void BM_CrbaUpperTriangle(benchmark::State& state, const Robot& robot) {
  Workspace w(robot);
  for (auto _ : state) benchmark::DoNotOptimize(crbaUpperTriangle(w.model, w.data, w.q).data());
}

void BM_ArticulatedBody(benchmark::State& state, const Robot& robot) {
  Workspace w(robot);
  for (auto _ : state) {
    articulatedBodyForwardDynamics(w.model, w.data, w.q, w.v, w.a);
    benchmark::DoNotOptimize(w.data.ddq.data());
  }
}

/// Factorise M and solve one right-hand side: the sparse LTL against Eigen's dense LLT.
void BM_MassMatrixLtl(benchmark::State& state, const Robot& robot) {
  Workspace w(robot);
  crba(w.model, w.data, w.q);
  for (auto _ : state) {
    factorizeMassMatrixLtl(w.data);
    w.data.ddq = w.a;
    solveMassMatrixLtl(w.data, w.data.ddq);
    benchmark::DoNotOptimize(w.data.ddq.data());
  }
}

void BM_MassMatrixDenseLlt(benchmark::State& state, const Robot& robot) {
  Workspace w(robot);
  crba(w.model, w.data, w.q);
  for (auto _ : state) {
    w.data.M_llt.compute(w.data.M);
    w.data.ddq = w.a;
    w.data.M_llt.solveInPlace(w.data.ddq);
    benchmark::DoNotOptimize(w.data.ddq.data());
  }
}

/// What a whole-body controller needs each period: M, h and six Jacobians.
void BM_CrbaRneaSixJacobians(benchmark::State& state, const Robot& robot) {
  Workspace w(robot);
  for (auto _ : state) {
    crba(w.model, w.data, w.q);
    nonLinearEffects(w.model, w.data, w.q, w.v);
    sixJacobians(w);
    benchmark::DoNotOptimize(w.jacobian.data());
  }
}

int registerAll() {
  for (const Robot& r : kRobots) {
    if (!std::filesystem::exists(r.urdf)) continue;
    const std::string n = r.name;
    benchmark::RegisterBenchmark(("CRBA/" + n).c_str(), BM_Crba, r);
    benchmark::RegisterBenchmark(("RNEA/" + n).c_str(), BM_Rnea, r);
    benchmark::RegisterBenchmark(("FK+6Jacobians/" + n).c_str(), BM_ForwardKinematicsSixJacobians, r);
    benchmark::RegisterBenchmark(("CentroidalMap/" + n).c_str(), BM_CentroidalMap, r);
    benchmark::RegisterBenchmark(("ForwardDynamics/" + n).c_str(), BM_ForwardDynamics, r);
    benchmark::RegisterBenchmark(("CRBA+RNEA+6Jacobians/" + n).c_str(), BM_CrbaRneaSixJacobians, r);
    benchmark::RegisterBenchmark(("CRBAUpperTriangle/" + n).c_str(), BM_CrbaUpperTriangle, r);
    benchmark::RegisterBenchmark(("ABA/" + n).c_str(), BM_ArticulatedBody, r);
    benchmark::RegisterBenchmark(("MassMatrixLTL/" + n).c_str(), BM_MassMatrixLtl, r);
    benchmark::RegisterBenchmark(("MassMatrixDenseLLT/" + n).c_str(), BM_MassMatrixDenseLlt, r);
  }
  return 0;
}

const int registered = registerAll();

}  // namespace
}  // namespace hierarch
