#pragma once
// The run-time level switch of a solver without a priority matrix (hqp, tsid),
// made continuous: over [t1, t2] the Controller solves both the outgoing
// hierarchy (the solver instance configured before the switch, kept with its
// warm start) and the incoming one, and commands
//   x = (1 - s) x_out + s x_in,   s = cosineProgress(t, t1, t2).
// Every row of the problem is linear in x = (qdd, tau, w): a convex
// combination of two solutions that satisfy the equation of motion, the
// contacts and the bounds satisfies them too, so the blended command is as
// feasible as both. Strictness holds before t1 (the outgoing hierarchy) and
// after t2 (the incoming one); in between the output moves from one strict
// solution to the other, as GHC's alphas move between strict hierarchies.
//
// With `level_switches: references` (intermediate desired values, in the
// manner of Lee, Mansard & Park, T-RO 2012) the command is instead the new
// hierarchy's strict solution for steered references
//   b_i(s) = (1 - s) A_i x_out + s b_i,
// every task asking at first what it gets under the old hierarchy and at the
// end its own b_i. A task promoted above others whose b_i the bounds cannot
// meet no longer takes every direction at once (the blend mixes that
// solution in from the first step: on K3 the switch to 2▷1▷3 drove the light
// distal joints to their velocity bound, docs/results.md).
#include <memory>
#include <vector>

#include "hierarch/problem/hierarchy_solver.hpp"

namespace hierarch {

class SolutionBlend {
 public:
  /// Starts a blend from `outgoing` (configured, with the old hierarchy) over
  /// [t1, t2]; n = the layout's size, num_tasks = the controller's (the
  /// outgoing solver's output is sized as the Controller sizes its own, the
  /// SolverOutput contract). A blend already under way ends at once
  /// (its outgoing solver becomes the spare; a change in the middle of a
  /// blend jumps to the mix's incoming side). May allocate.
  void start(std::unique_ptr<HierarchySolver> outgoing, double t1, double t2, int n, const std::vector<Task*>& tasks);
  /// Whether a blend under way started at t1: a second change at the same
  /// instant joins it (the outgoing hierarchy stays the one before both).
  bool startsAt(double t1) const { return active_ && t1 == t1_; }
  /// Lets a blend under way end at t2 if that is later than its own end.
  void extendTo(double t2) {
    if (t2 > t2_) t2_ = t2;
  }
  /// Ends a blend under way (its outgoing solver becomes the spare).
  void stop();
  /// The solver instance of the last blend, for the next switch (null: none).
  std::unique_ptr<HierarchySolver> takeSpare() { return std::move(spare_); }
  /// Whether the output at `time` mixes the outgoing hierarchy in.
  bool active(double time) const { return active_ && time < t2_; }
  /// Solves the outgoing hierarchy and mixes its x into `incoming.x` (the
  /// solution of the hierarchy switched to, Optimal). When the outgoing
  /// solve fails the blend ends and `incoming` is kept. Allocation-free;
  /// ends the blend when time >= t2.
  void mix(const ControlContext& ctx, const std::vector<Task*>& tasks, const std::vector<Constraint*>& constraints,
           SolverOutput& incoming);


  /// `level_switches: references`: solves the outgoing hierarchy (its x is
  /// kept for steerReferences). False, and the blend ends, when it fails or
  /// the blend is over: the incoming solver then solves the tasks' own b.
  bool solveOutgoing(const ControlContext& ctx, const std::vector<Task*>& tasks,
                     const std::vector<Constraint*>& constraints);
  /// b_i <- (1 - s) A_i x_out + s b_i for every task (the tasks of start()),
  /// after solveOutgoing; restoreReferences() puts the tasks' own b back.
  /// Allocation-free.
  void steerReferences(double time, const std::vector<Task*>& tasks);
  void restoreReferences(const std::vector<Task*>& tasks);
  /// QP iterations of the last outgoing solve.
  int outgoingIterations() const { return out_.iterations; }

 private:
  std::vector<VectorX> own_b_;  // the tasks' own b while steered
  std::unique_ptr<HierarchySolver> outgoing_, spare_;
  SolverOutput out_;
  double t1_ = 0.0, t2_ = 0.0;
  bool active_ = false;
};

}  // namespace hierarch
