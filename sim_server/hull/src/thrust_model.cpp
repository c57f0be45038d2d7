#include "convoy/hull/thrust_model.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace convoy::hull {

ThrustCurve fit_thrust_curve(std::span<const double> zeta_pct, std::span<const double> force_n) {
  if (zeta_pct.size() != force_n.size()) {
    throw std::invalid_argument("fit_thrust_curve: " + std::to_string(zeta_pct.size()) +
                                " inputs but " + std::to_string(force_n.size()) + " forces");
  }
  if (zeta_pct.size() < 2) {
    throw std::invalid_argument("fit_thrust_curve: need at least 2 samples, got " +
                                std::to_string(zeta_pct.size()));
  }
  const auto n = static_cast<Eigen::Index>(zeta_pct.size());
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double z = zeta_pct[static_cast<std::size_t>(i)];
    a(i, 0) = z;
    a(i, 1) = z * z;
    b(i) = force_n[static_cast<std::size_t>(i)];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < 2) {
    throw std::invalid_argument("fit_thrust_curve: samples do not determine both coefficients");
  }
  const Eigen::Vector2d theta = qr.solve(b);
  return ThrustCurve{theta(0), theta(1)};
}

double thruster_force_n(double zeta_pct, const ThrustCurve& forward, const ThrustCurve& reverse,
                        double force_limit_n) {
  double f = 0.0;
  if (zeta_pct >= 0.0) {
    f = forward.lin_n_per_pct * zeta_pct + forward.quad_n_per_pct2 * zeta_pct * zeta_pct;
  } else {
    const double z = -zeta_pct;
    f = -(reverse.lin_n_per_pct * z + reverse.quad_n_per_pct2 * z * z);
  }
  return std::clamp(f, -force_limit_n, force_limit_n);
}

}  // namespace convoy::hull
