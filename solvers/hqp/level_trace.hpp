#pragma once
// A diagnostic trace of the HQP cascade (option `trace: FILE`): one CSV line
// per control step and level with what decides the level's solution: the
// singular values of the level's rows on the free directions (A_k Z) relative
// to the rank threshold, the rank kept, whether the seen block had to be
// damped for the backend, the refinement steps, the largest singularity-robust
// damping lambda_i^2 applied, the level QP points refused so far (outside
// their inequalities), and the inequality rows active after the level (row index and
// side, in the controller's constraint order). Off by default; when on it
// allocates (it is for measurements, not for the control loop).
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "hierarch/spatial/spatial_vector.hpp"

namespace hierarch::solvers {

class HqpLevelTrace {
 public:
  HqpLevelTrace() = default;
  HqpLevelTrace(const HqpLevelTrace&) = delete;
  HqpLevelTrace& operator=(const HqpLevelTrace&) = delete;

  /// Opens (truncates) `path`, or shares it with the live traces of other
  /// instances on the same path (the Controller's blended level switches
  /// run two: docs/config.md); false when it cannot be written.
  bool open(const std::string& path) {
    auto& files = openFiles();
    file_ = files[path].lock();
    if (!file_) {
      std::FILE* f = std::fopen(path.c_str(), "w");
      if (!f) return false;
      std::fprintf(f, "step,level,rows,free,rank,sigma_max,sigma_min_seen,sigma_first_unseen,threshold,seen_damped,refinements,sr_damping,refused,active\n");
      file_ = std::make_shared<SharedFile>(f);
      files[path] = file_;
    }
    claim();
    return true;
  }
  /// The instance configured last writes the file: during a blended switch
  /// the trace follows the hierarchy switched to.
  void claim() {
    if (file_) file_->owner = this;
  }
  bool on() const { return file_ && file_->owner == this; }
  /// The step of the controller's time (1 at t = 0), the same in every instance.
  void nextStep(double time, double dt) { step_ = std::lround(time / dt) + 1; }

  /// Before the elimination: the singular values of A_k Z (m x r) and the threshold.
  void levelRows(const Eigen::Ref<const MatrixX>& AZ, double threshold) {
    sv_ = Eigen::JacobiSVD<MatrixX>(AZ).singularValues();
    threshold_ = threshold;
  }

  /// After the level moved x: its outcome and the inequality rows at a bound.
  void levelDone(int level, int rows, int free, int rank, bool seen_damped, int refinements, double sr_damping,
                 long refused, const MatrixX& Ain, const VectorX& lower, const VectorX& upper, const VectorX& x) {
    const double smax = sv_.size() ? sv_[0] : 0.0;
    const double smin = rank > 0 && rank <= sv_.size() ? sv_[rank - 1] : 0.0;
    const double sunseen = rank < sv_.size() ? sv_[rank] : 0.0;
    std::fprintf(file_->file, "%ld,%d,%d,%d,%d,%.6e,%.6e,%.6e,%.6e,%d,%d,%.6e,%ld,", step_, level, rows, free, rank, smax, smin,
                 sunseen, threshold_, seen_damped ? 1 : 0, refinements, sr_damping, refused);
    const VectorX ax = Ain * x;
    for (int i = 0; i < ax.size(); ++i) {
      const double tol = 1e-7 * (1.0 + Ain.row(i).norm() + std::abs(ax[i]));
      if (ax[i] >= upper[i] - tol) std::fprintf(file_->file, "%d+ ", i);
      if (ax[i] <= lower[i] + tol) std::fprintf(file_->file, "%d- ", i);
    }
    std::fprintf(file_->file, "\n");
  }

 private:
  struct SharedFile {
    explicit SharedFile(std::FILE* f) : file(f) {}
    ~SharedFile() { std::fclose(file); }
    std::FILE* file;
    const HqpLevelTrace* owner = nullptr;
  };
  static std::map<std::string, std::weak_ptr<SharedFile>>& openFiles() {
    static std::map<std::string, std::weak_ptr<SharedFile>> files;
    return files;
  }
  std::shared_ptr<SharedFile> file_;
  long step_ = 0;
  VectorX sv_;
  double threshold_ = 0.0;
};

}  // namespace hierarch::solvers
