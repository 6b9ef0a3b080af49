// rcssserver's visual distance quantisation, d' = Quantize(exp(Quantize(log(d + EPS), q)), 0.1), with exp tabulated.
#pragma once

#include <cmath>
#include <vector>

namespace minisim {

/// Quantize(v, q) = rint(v / q) * q (v unchanged when q <= 0).
inline double quantize(double v, double q) { return q > 0.0 ? std::rint(v / q) * q : v; }

/// The quantised distance for one quantize step; exp of each log step is precomputed (same values as computing it).
class QuantTable {
 public:
  /// `q` is quantize_step or quantize_step_l; distances up to `max_dist_m` use the table.
  explicit QuantTable(double q = 0.1, double max_dist_m = 300.0);
  /// Quantised distance of `d` metres (log(d + EPS) / q is taken as a product with 1/q).
  double operator()(double d) const {
    if (q_ <= 0.0) return quantize(d, 0.1);
    const double k = std::rint(std::log(d + kEps) * inv_q_);
    const long i = static_cast<long>(k) - k_min_;
    if (i >= 0 && i < static_cast<long>(values_.size())) return values_[static_cast<std::size_t>(i)];
    return quantize(std::exp(k * q_), 0.1);
  }
  static constexpr double kEps = 1.0e-10;  ///< rcssserver EPS added before the log

 private:
  double q_;
  double inv_q_ = 0.0;
  long k_min_ = 0;
  std::vector<double> values_;
};

}  // namespace minisim
