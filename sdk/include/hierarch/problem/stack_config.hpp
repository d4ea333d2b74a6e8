#pragma once
// The solver-agnostic stack of a configuration (docs/config.md): the task
// hierarchy, named once at the top level of the file,
//
//   levels: [[end_effector], [elbow, head], [posture]]
//
// and each solver's own options in a block named after the solver,
//
//   solver:
//     type: ghc                 # the solver used (or --solver / ControllerOverrides)
//     ghc: {regularization: 1.0e-4}
//     hqp: {rank_tolerance: 1.0e-7}
//
// so that one file runs under every solver. Files of the former form
// (`levels` or options directly under `solver:`) get an error saying how to
// rewrite them.
#include <string>
#include <vector>

#include "hierarch/config/config_node.hpp"
#include "hierarch/problem/priorities.hpp"

namespace hierarch {

/// Reads the top-level `levels:` against the task names (every task in
/// exactly one level; a level may be a single name). Without the key: one
/// level per task, in list order, and `given` false.
Priorities readLevels(const ConfigNode& config, const std::vector<std::string>& task_names, bool& given);

/// The hierarchy as task names, level by level.
std::vector<std::vector<std::string>> levelNames(const Priorities& priorities,
                                                 const std::vector<std::string>& task_names);

/// Checks the `solver:` node: `type` and blocks named after known solver
/// types only (an old-form key gets a rewrite hint, a near-miss a
/// suggestion). Returns the names of the blocks present.
std::vector<std::string> checkSolverNode(const ConfigNode& solver, const std::vector<std::string>& solver_types);

/// The options block of `type` under `solver:`, or an empty map (context
/// "solver: <type>") when the file has none.
ConfigNode solverOptions(const ConfigNode& solver, const std::string& type);

}  // namespace hierarch
