#include "aerowrench/optimise/clp_lp.hpp"

#include <ClpSimplex.hpp>
#include <CoinFinite.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace aerowrench::optimise {

namespace {

double to_clp(double v) {
  if (v == INFINITY) return COIN_DBL_MAX;
  if (v == -INFINITY) return -COIN_DBL_MAX;
  return v;
}

std::vector<double> to_clp(const Eigen::VectorXd& v) {
  std::vector<double> out(static_cast<std::size_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) out[static_cast<std::size_t>(i)] = to_clp(v(i));
  return out;
}

// ClpSimplex::dual start/finish bits: 1 keeps the work areas and factorisation, 2 reuses them.
constexpr int kKeepFactorisation = 1, kReuseFactorisation = 2;

}  // namespace

ClpLp::ClpLp(const Eigen::MatrixXd& A, const Eigen::VectorXd& row_lo, const Eigen::VectorXd& row_hi,
             const Eigen::VectorXd& cost, const Eigen::VectorXd& col_lo,
             const Eigen::VectorXd& col_hi)
    : model_(std::make_unique<ClpSimplex>()) {
  const int rows = static_cast<int>(A.rows()), cols = static_cast<int>(A.cols());
  if (row_lo.size() != rows || row_hi.size() != rows || cost.size() != cols ||
      col_lo.size() != cols || col_hi.size() != cols)
    throw std::invalid_argument("clp_minimise: size mismatch");
  if (!A.allFinite() || !cost.allFinite())
    throw std::invalid_argument("clp_minimise: non-finite matrix or cost");
  std::vector<CoinBigIndex> start(static_cast<std::size_t>(cols) + 1);
  std::vector<int> index;
  std::vector<double> value;
  for (int c = 0; c < cols; ++c) {
    start[static_cast<std::size_t>(c)] = static_cast<CoinBigIndex>(index.size());
    for (int r = 0; r < rows; ++r) {
      if (A(r, c) != 0.0) {
        index.push_back(r);
        value.push_back(A(r, c));
      }
    }
  }
  start[static_cast<std::size_t>(cols)] = static_cast<CoinBigIndex>(index.size());
  const std::vector<double> clo = to_clp(col_lo), chi = to_clp(col_hi), rlo = to_clp(row_lo),
                            rhi = to_clp(row_hi);
  const std::vector<double> obj(cost.data(), cost.data() + cols);
  model_->setLogLevel(0);
  model_->loadProblem(cols, rows, start.data(), index.data(), value.data(), clo.data(), chi.data(),
                      obj.data(), rlo.data(), rhi.data());
}

ClpLp::~ClpLp() = default;

void ClpLp::set_row_bounds(int row, double lo, double hi) {
  if (row < 0 || row >= model_->numberRows())
    throw std::out_of_range("ClpLp::set_row_bounds: no such row");
  model_->setRowLower(row, to_clp(lo));
  model_->setRowUpper(row, to_clp(hi));
}

LpResult ClpLp::solve() {
  model_->dual(0, solved_ ? kKeepFactorisation | kReuseFactorisation : kKeepFactorisation);
  solved_ = true;
  LpResult result;
  if (!model_->isProvenOptimal()) return result;
  result.optimal = true;
  result.objective = model_->objectiveValue();
  result.x =
      Eigen::Map<const Eigen::VectorXd>(model_->primalColumnSolution(), model_->numberColumns());
  return result;
}

LpResult clp_minimise(const Eigen::MatrixXd& A, const Eigen::VectorXd& row_lo,
                      const Eigen::VectorXd& row_hi, const Eigen::VectorXd& cost,
                      const Eigen::VectorXd& col_lo, const Eigen::VectorXd& col_hi) {
  return ClpLp(A, row_lo, row_hi, cost, col_lo, col_hi).solve();
}

}  // namespace aerowrench::optimise
