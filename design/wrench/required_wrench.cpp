#include "aerowrench/design/required_wrench.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace aerowrench {

RequiredWrenchSet park_kim_required_set(double mass_kg, double gravity_mps2, double ball_radius_N,
                                        double contact_force_N,
                                        const Eigen::Vector3d& contact_direction) {
  if (!(mass_kg * gravity_mps2 > 0.0) || !std::isfinite(mass_kg * gravity_mps2))
    throw std::invalid_argument("park_kim_required_set: m g must be positive and finite");
  if (!(ball_radius_N >= 0.0) || !std::isfinite(ball_radius_N))
    throw std::invalid_argument("park_kim_required_set: F_h must be finite and >= 0");
  if (!(contact_force_N >= 0.0) || !std::isfinite(contact_force_N))
    throw std::invalid_argument("park_kim_required_set: F_c must be finite and >= 0");
  if (!(contact_direction.norm() > 0.0) || !contact_direction.allFinite())
    throw std::invalid_argument(
        "park_kim_required_set: contact direction must be a non-zero finite vector");
  RequiredWrenchSet rw;
  rw.hover(2) = mass_kg * gravity_mps2;
  rw.ball_radius_N = ball_radius_N;
  Eigen::Matrix<double, 6, 1> contact = rw.hover;
  contact.head<3>() += contact_force_N * contact_direction.normalized();
  rw.contacts.push_back(contact);
  return rw;
}

double support(const RequiredWrenchSet& rw, const Eigen::Matrix<double, 6, 1>& c) {
  double h = c.dot(rw.hover) + rw.ball_radius_N * c.head<3>().norm();
  for (const auto& w : rw.contacts) h = std::max(h, c.dot(w));
  return h;
}

double containment_margin(const HyperplaneSet& aw, const RequiredWrenchSet& rw) {
  if (aw.C.rows() > 0 && aw.C.cols() != 6)
    throw std::invalid_argument("containment_margin: AW must be a 6-D wrench set");
  if (aw.rank < 6) return -std::numeric_limits<double>::infinity();
  double margin = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < aw.C.rows(); ++j) {
    const Eigen::Matrix<double, 6, 1> c = aw.C.row(j).transpose();
    margin = std::min(margin, aw.d(j) - support(rw, c));
  }
  return margin;
}

std::vector<Eigen::Matrix<double, 6, 1>> sample_required_set(const RequiredWrenchSet& rw,
                                                             int ball_samples) {
  if (ball_samples < 0) throw std::invalid_argument("sample_required_set: negative sample count");
  std::vector<Eigen::Matrix<double, 6, 1>> points{rw.hover};
  points.insert(points.end(), rw.contacts.begin(), rw.contacts.end());
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < ball_samples; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / ball_samples;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    Eigen::Matrix<double, 6, 1> w = rw.hover;
    w.head<3>() += rw.ball_radius_N *
                   Eigen::Vector3d(rho * std::cos(golden * k), rho * std::sin(golden * k), z);
    points.push_back(w);
  }
  return points;
}

}  // namespace aerowrench
