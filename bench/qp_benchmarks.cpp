// QP backends on random strictly convex QPs shaped like a whole-body control
// step: n variables, n/4 equalities, n two-sided rows, bounds on every
// variable, about a third of the rows and bounds active at the optimum (see
// tests/qp/random_qp.hpp). Named QpActiveSet{Cold,Warm}/n and QpBackend/type/n.
//
// A sequence of 16 slightly perturbed problems (g and the row bounds moved by
// ~1e-3, as between two control ticks or two HQP refinement steps: H and A
// unchanged) is solved in turn:
//   Cold: warm start off (every solve from scratch, Cholesky of H included).
//   Warm: hotstart from the previous solve (its factors and working set).
// QpHotstartTarget{Cold,Warm}: the same on issue #13's size (100 variables,
// 18 equalities, 76 two-sided rows, no bounds).
// QpActiveSetWarmMatricesMoved/n: H and A moved too (by ~1e-6 relative), so
// that the warm start refactorises H and re-adds the working set in a block.
// QpUnconstrained/n: a dense H and nothing else (the factorisation and two
// substitutions), for the dense/profile crossover.
// Counters: iterations per solve (adds + drops), active constraints.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "hierarch/qp/active_set_qp.hpp"
#include "hierarch/registry/plugin_registry.hpp"
#include "qp/random_qp.hpp"

namespace hierarch {
namespace {

test::RandomQpSpec controlLikeSpec(int n) {
  test::RandomQpSpec spec;
  spec.n = n;
  spec.n_eq = n / 4;
  spec.n_in = n;
  spec.bounds = true;
  spec.active_fraction = 0.25;
  return spec;
}

// Issue #13's hotstart target: 100 variables, 18 equalities, 76 inequality rows.
test::RandomQpSpec targetSpec() {
  test::RandomQpSpec spec;
  spec.n = 100;
  spec.n_eq = 18;
  spec.n_in = 76;
  spec.bounds = false;
  spec.active_fraction = 0.4;
  return spec;
}

test::KnownQp knownQp(const test::RandomQpSpec& spec, unsigned seed) {
  std::mt19937 rng(seed);
  return test::randomKnownQp(rng, spec);
}

test::KnownQp controlLikeQp(int n, unsigned seed) { return knownQp(controlLikeSpec(n), seed); }

// Neighbours of `base`: g and the row bounds moved by ~1e-3; with
// matrix_noise > 0 also H (symmetrically, on its diagonal) and A, relatively.
std::vector<QpProblem> perturbedSequence(const QpProblem& base, int count, unsigned seed, double matrix_noise = 0.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1e-3);
  std::normal_distribution<double> relative(0.0, matrix_noise > 0.0 ? matrix_noise : 1.0);
  std::vector<QpProblem> out;
  for (int k = 0; k < count; ++k) {
    QpProblem p = base;
    if (matrix_noise > 0.0) {
      for (int j = 0; j < p.numVariables(); ++j) p.H(j, j) *= 1.0 + std::abs(relative(rng));
      for (int j = 0; j < p.A.cols(); ++j)
        for (int i = 0; i < p.A.rows(); ++i) p.A(i, j) *= 1.0 + relative(rng);
    }
    for (int j = 0; j < p.numVariables(); ++j) p.g(j) += noise(rng);
    for (int i = 0; i < p.numInequalities(); ++i) {
      const double shift = noise(rng);
      p.l(i) += shift;
      p.u(i) += shift;
    }
    out.push_back(p);
  }
  return out;
}

// Both variants solve the same sequence of 16 perturbed problems in turn (so
// that cache effects are equal); only the warm start differs.
void runSequence(benchmark::State& state, const test::RandomQpSpec& spec, bool warm_start, double matrix_noise) {
  const int n = spec.n;
  const test::KnownQp known = knownQp(spec, 7);
  const std::vector<QpProblem> sequence = perturbedSequence(known.problem, 16, 8, matrix_noise);
  ActiveSetQp qp;
  qp.warm_start = warm_start;
  qp.reserve(n, known.problem.numEqualities(), known.problem.numInequalities());
  QpResult result;
  result.x.resize(n);
  qp.solve(sequence.back(), result);  // Something to start warm from.
  long iterations = 0, solves = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    qp.solve(sequence[k], result);
    benchmark::DoNotOptimize(result.x.data());
    if (result.status != QpStatus::Optimal) {
      state.SkipWithError("not optimal");
      break;
    }
    iterations += result.iterations;
    ++solves;
    k = (k + 1) % sequence.size();
  }
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(std::max(solves, 1L));
  state.counters["active"] = static_cast<double>(qp.activeSet().size());
}

void BM_QpActiveSetCold(benchmark::State& state) {
  runSequence(state, controlLikeSpec(static_cast<int>(state.range(0))), false, 0.0);
}
void BM_QpActiveSetWarm(benchmark::State& state) {
  runSequence(state, controlLikeSpec(static_cast<int>(state.range(0))), true, 0.0);
}
void BM_QpActiveSetWarmMatricesMoved(benchmark::State& state) {
  runSequence(state, controlLikeSpec(static_cast<int>(state.range(0))), true, 1e-6);
}
void BM_QpHotstartTargetCold(benchmark::State& state) { runSequence(state, targetSpec(), false, 0.0); }
void BM_QpHotstartTargetWarm(benchmark::State& state) { runSequence(state, targetSpec(), true, 0.0); }
void BM_QpHotstartTargetWarmMatricesMoved(benchmark::State& state) { runSequence(state, targetSpec(), true, 1e-6); }

// A dense random H and no constraint: the factorisation and two substitutions.
void BM_QpUnconstrained(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  test::RandomQpSpec spec;
  spec.n = n;
  spec.n_eq = 0;
  spec.n_in = 0;
  spec.bounds = false;
  const test::KnownQp known = knownQp(spec, 3);
  ActiveSetQp qp;
  qp.warm_start = false;
  qp.reserve(n, 0, 0);
  QpResult result;
  result.x.resize(n);
  for (auto _ : state) {
    qp.solve(known.problem, result);
    benchmark::DoNotOptimize(result.x.data());
  }
  if (result.status != QpStatus::Optimal) state.SkipWithError("not optimal");
}

// The plugin backends on the same problems, for comparison (through the registry).
void BM_QpBackend(benchmark::State& state, const char* type) {
  const int n = static_cast<int>(state.range(0));
  const test::KnownQp known = controlLikeQp(n, 7);
  std::unique_ptr<QpBackend> qp;
  try {
    qp = PluginRegistry::global().createQpBackend(type, ConfigNode());
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  QpResult result;
  long iterations = 0, solves = 0;
  for (auto _ : state) {
    qp->solve(known.problem, result);
    benchmark::DoNotOptimize(result.x.data());
    iterations += result.iterations;
    ++solves;
  }
  if (result.status != QpStatus::Optimal) state.SkipWithError("not optimal");
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(std::max(solves, 1L));
}

BENCHMARK(BM_QpActiveSetCold)->Arg(20)->Arg(50)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QpActiveSetWarm)->Arg(20)->Arg(50)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QpActiveSetWarmMatricesMoved)->Arg(20)->Arg(50)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QpHotstartTargetCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QpHotstartTargetWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QpHotstartTargetWarmMatricesMoved)->Unit(benchmark::kMicrosecond);
// The two factorisations on an unconstrained QP (factorisation + two
// substitutions): range(0) = n, range(1) = the block size of a block-diagonal
// H (n: dense), range(2) = 1 profile, 2 dense. For the Automatic choice.
void BM_QpFactorisation(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int block = static_cast<int>(state.range(1));
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  QpProblem p;
  p.resize(n, 0, 0);
  p.lb.resize(0);
  p.ub.resize(0);
  for (int b0 = 0; b0 < n; b0 += block) {
    const int size = std::min(block, n - b0);
    Eigen::MatrixXd B(size, size);
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) B(i, j) = normal(rng);
    p.H.block(b0, b0, size, size) = B * B.transpose() / size + 0.5 * Eigen::MatrixXd::Identity(size, size);
  }
  for (int j = 0; j < n; ++j) p.g(j) = normal(rng);
  ActiveSetQp qp;
  qp.warm_start = false;
  qp.factorisation = state.range(2) == 1 ? ActiveSetQp::Factorisation::Profile : ActiveSetQp::Factorisation::Dense;
  qp.reserve(n, 0, 0);
  QpResult result;
  result.x.resize(n);
  for (auto _ : state) {
    qp.solve(p, result);
    benchmark::DoNotOptimize(result.x.data());
  }
  if (result.status != QpStatus::Optimal) state.SkipWithError("not optimal");
}

BENCHMARK(BM_QpUnconstrained)->Arg(10)->Arg(20)->Arg(30)->Arg(40)->Arg(60)->Arg(80)->Arg(120)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QpFactorisation)
    ->ArgsProduct({{10, 20, 30, 40, 60, 80, 120, 200, 300}, {1000}, {1, 2}})
    ->ArgsProduct({{120, 300}, {10, 20, 40, 60}, {1, 2}})
    ->ArgsProduct({{30, 60}, {10, 15, 20, 30}, {1, 2}})
    ->ArgsProduct({{120}, {80, 100}, {1, 2}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QpBackend, ipopt, "ipopt")->Arg(20)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QpBackend, nlopt, "nlopt")->Arg(20)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hierarch
