#pragma once
// The stages of GHC's strict cascade (strict_cascade.hpp): which motion
// variables are optimised before which, read from the projectors' alphas.
//
// Variable b (a level's qdd'_b) is strictly below variable c when b's
// projector carries alpha = 1 towards a task of c's level (b is projected
// wholly into that task's null space, alpha_cb = 0). Its stage is the length
// of the longest chain of such relations above it: stage 0 for the variables
// nothing is strictly above, stage k + 1 below a variable of stage k. Pairs
// with 0 < alpha < 1 (a transition in progress, soft priorities) create no
// relation and share a stage, as in the paper's single QP. A cycle of strict
// relations (an inconsistent alpha matrix) is cut after `blocks` rounds.
// Allocation-free after resize().
#include <algorithm>
#include <vector>

#include "generalized_projector.hpp"

namespace hierarch::ghc {

class StrictStages {
 public:
  /// blocks: the motion variables; task_block[k]: the variable of task k's
  /// level (-1 for a wrench task); leader[b]: the task whose projector maps b
  /// (-1 for a block no level uses).
  void resize(int blocks) {
    stage_.assign(blocks, 0);
    next_.assign(blocks, 0);
  }

  /// Recomputes the stages. alpha(leader, k) of the projectors decides.
  void compute(const GeneralizedProjectors& projectors, const std::vector<int>& task_block,
               const std::vector<int>& leader) {
    const int blocks = static_cast<int>(stage_.size());
    const int nt = static_cast<int>(task_block.size());
    std::fill(stage_.begin(), stage_.end(), 0);
    for (int round = 0; round < blocks; ++round) {
      bool changed = false;
      for (int b = 0; b < blocks; ++b) {
        int s = 0;
        if (leader[b] >= 0)
          for (int k = 0; k < nt; ++k) {
            const int c = task_block[k];
            if (c < 0 || c == b || leader[c] < 0) continue;
            if (projectors.alpha(leader[b], k) >= kStrict) s = std::max(s, stage_[c] + 1);
          }
        next_[b] = s;
        changed = changed || s != stage_[b];
      }
      std::swap(stage_, next_);
      if (!changed) break;
    }
    count_ = 0;
    for (const int s : stage_) count_ = std::max(count_, s + 1);
  }

  int stage(int block) const { return stage_[block]; }
  /// 1 + the largest stage (1 when no variable is strictly below another).
  int count() const { return count_; }

  /// An alpha this close to 1 counts as strict (the cosine ramps end exactly).
  static constexpr double kStrict = 1.0 - 1e-12;

 private:
  std::vector<int> stage_, next_;
  int count_ = 1;
};

}  // namespace hierarch::ghc
