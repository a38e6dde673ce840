#include "aerowrench/design/wrench_set.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerowrench {

double smooth_max0(double x, double epsilon) {
  if (epsilon <= 0.0) return x > 0.0 ? x : 0.0;
  return 0.5 * (x + std::sqrt(x * x + epsilon));
}

namespace {

void check_inputs(const Eigen::MatrixXd& M, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                  double epsilon) {
  const Eigen::Index m = M.rows(), n = M.cols();
  if (m < 2 || m > 6)
    throw std::invalid_argument("hyperplane_shifting: M needs 2..6 rows, has " + std::to_string(m));
  if (n < m || n > 12)
    throw std::invalid_argument("hyperplane_shifting: M needs rows..12 columns, has " +
                                std::to_string(n));
  if (lo.size() != n || hi.size() != n)
    throw std::invalid_argument("hyperplane_shifting: bounds must have one entry per column");
  if (!M.allFinite() || !lo.allFinite() || !hi.allFinite() || !std::isfinite(epsilon) ||
      epsilon < 0.0)
    throw std::invalid_argument("hyperplane_shifting: non-finite input or negative epsilon");
  if ((lo.array() > hi.array()).any())
    throw std::invalid_argument("hyperplane_shifting: lower bound above upper bound");
}

// Advances `index` (sorted, size k, values < n) to the next k-subset; false after the last.
bool next_subset(std::vector<int>& index, int n) {
  const int k = static_cast<int>(index.size());
  int i = k - 1;
  while (i >= 0 && index[i] == n - k + i) --i;
  if (i < 0) return false;
  ++index[i];
  for (int j = i + 1; j < k; ++j) index[j] = index[j - 1] + 1;
  return true;
}

double facet_offset(const Eigen::VectorXd& p, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                    double epsilon) {
  double d = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i)
    d += lo(i) * p(i) + smooth_max0((hi(i) - lo(i)) * p(i), epsilon);
  return d;
}

}  // namespace

HyperplaneSet hyperplane_shifting(const Eigen::MatrixXd& M, const Eigen::VectorXd& lo,
                                  const Eigen::VectorXd& hi, double epsilon,
                                  double dependence_tolerance) {
  check_inputs(M, lo, hi, epsilon);
  const int m = static_cast<int>(M.rows()), n = static_cast<int>(M.cols()), k = m - 1;
  std::vector<Eigen::VectorXd> normals;
  std::vector<double> offsets;
  HyperplaneSet set;
  {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
    const Eigen::VectorXd sv = svd.singularValues();
    set.rank = static_cast<int>((sv.array() > dependence_tolerance * sv(0)).count());
    if (sv(0) == 0.0) set.rank = 0;
  }
  std::vector<int> index(k);
  for (int i = 0; i < k; ++i) index[i] = i;
  Eigen::MatrixXd A(k, m);
  do {
    ++set.subsets;
    for (int r = 0; r < k; ++r) A.row(r) = M.col(index[r]).transpose();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
    const double scale = A.rowwise().norm().maxCoeff();
    if (scale == 0.0 || svd.singularValues()(k - 1) <= dependence_tolerance * scale) {
      ++set.dependent_subsets;
      continue;
    }
    const Eigen::VectorXd c = svd.matrixV().col(m - 1);
    const Eigen::VectorXd p = M.transpose() * c;
    normals.push_back(c);
    offsets.push_back(facet_offset(p, lo, hi, epsilon));
    normals.push_back(-c);
    offsets.push_back(facet_offset(-p, lo, hi, epsilon));
  } while (next_subset(index, n));
  set.C.resize(static_cast<Eigen::Index>(normals.size()), m);
  set.d.resize(static_cast<Eigen::Index>(normals.size()));
  for (std::size_t j = 0; j < normals.size(); ++j) {
    set.C.row(static_cast<Eigen::Index>(j)) = normals[j].transpose();
    set.d(static_cast<Eigen::Index>(j)) = offsets[j];
  }
  return set;
}

bool contains(const HyperplaneSet& set, const Eigen::VectorXd& w, double tolerance) {
  if (w.size() != set.C.cols())
    throw std::invalid_argument("contains: wrench size does not match the facet normals");
  return set.rank == set.C.cols() && ((set.C * w - set.d).array() <= tolerance).all();
}

}  // namespace aerowrench
