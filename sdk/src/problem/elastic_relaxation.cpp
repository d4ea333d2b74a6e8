#include "hierarch/problem/elastic_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hierarch {
namespace {
constexpr double kRegularisation = 1e-6;
constexpr double kInf = std::numeric_limits<double>::infinity();  ///< eps on |x|^2: a unique x, negligible against the slacks
}  // namespace

void ElasticRelaxation::configure(const std::vector<Constraint*>& constraints, int num_variables) {
  n_ = num_variables;
  m_ = n_eq_ = 0;
  offsets_.clear();
  for (const Constraint* c : constraints) {
    offsets_.push_back(m_);
    m_ += c->numInequalities();
    n_eq_ += c->numEqualities();
  }
  scale_.assign(static_cast<std::size_t>(m_), 1.0);
  widening_.assign(static_cast<std::size_t>(m_), 0.0);
  problem_.resize(n_ + m_, n_eq_, 2 * m_);
  problem_.H.diagonal().head(n_).setConstant(kRegularisation);
  problem_.H.diagonal().tail(m_).setOnes();
  problem_.lb.tail(m_).setZero();  // s >= 0
  qp_.options.max_iterations = 10 * (n_ + 3 * m_) + 100;
  qp_.reserve(n_ + m_, n_eq_, 2 * m_);
  result_.x.resize(n_ + m_);
  result_.message.reserve(256);
}

void ElasticRelaxation::fill(const std::vector<Constraint*>& constraints) {
  const double inf = std::numeric_limits<double>::infinity();
  int eq = 0;
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    const Constraint& c = *constraints[k];
    const int ne = c.numEqualities(), ni = c.numInequalities();
    problem_.A_eq.block(eq, 0, ne, n_) = c.equalityMatrix();
    problem_.b_eq.segment(eq, ne) = c.equalityVector();
    eq += ne;
    for (int r = 0; r < ni; ++r) {
      const int i = offsets_[k] + r;
      const double nu = std::max(1.0, c.inequalityMatrix().row(r).norm());
      scale_[static_cast<std::size_t>(i)] = nu;
      // Row 2i: a x + nu s >= l; row 2i + 1: a x - nu s <= u (each one-sided).
      problem_.A.row(2 * i).head(n_) = c.inequalityMatrix().row(r);
      problem_.A.row(2 * i + 1).head(n_) = c.inequalityMatrix().row(r);
      problem_.A(2 * i, n_ + i) = nu;
      problem_.A(2 * i + 1, n_ + i) = -nu;
      problem_.l[2 * i] = c.lowerBound()[r];
      problem_.u[2 * i] = inf;
      problem_.l[2 * i + 1] = -inf;
      problem_.u[2 * i + 1] = c.upperBound()[r];
    }
  }
}

bool ElasticRelaxation::solve(const std::vector<Constraint*>& constraints) {
  culprit_ = Culprit{};
  std::fill(widening_.begin(), widening_.end(), 0.0);
  fill(constraints);
  // First with the rows that must not give held (their slacks at 0), then, if
  // that is infeasible too, with every row free to give.
  for (std::size_t k = 0; k < constraints.size(); ++k)
    problem_.ub.segment(n_ + offsets_[k], constraints[k]->numInequalities())
        .setConstant(constraints[k]->relaxableFirst() ? kInf : 0.0);
  qp_.clearWarmStart();
  if (qp_.solve(problem_, result_) != QpStatus::Optimal) {
    problem_.ub.tail(m_).setConstant(kInf);
    qp_.clearWarmStart();
    if (qp_.solve(problem_, result_) != QpStatus::Optimal) return false;
  }
  double worst = 0.0;  // the largest weighted widening names the cause
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    const Constraint& c = *constraints[k];
    for (int r = 0; r < c.numInequalities(); ++r) {
      const int i = offsets_[k] + r;
      const double s = std::max(0.0, result_.x[n_ + i]);
      widening_[static_cast<std::size_t>(i)] = s * scale_[static_cast<std::size_t>(i)];
      if (s <= worst) continue;
      worst = s;
      const double ax = c.inequalityMatrix().row(r).dot(result_.x.head(n_));
      culprit_ = Culprit{static_cast<int>(k), r, ax < c.lowerBound()[r], widening_[static_cast<std::size_t>(i)]};
    }
  }
  return true;
}

}  // namespace hierarch
