// Builds the quantisation table: for each log step k, Quantize(exp(k * q), 0.1).
#include "minisim/core/quantize.hpp"

namespace minisim {

QuantTable::QuantTable(double q, double max_dist_m) : q_(q) {
  if (q_ <= 0.0) return;
  inv_q_ = 1.0 / q_;
  k_min_ = static_cast<long>(std::floor(std::log(kEps) / q_)) - 1;
  const long k_max = static_cast<long>(std::ceil(std::log(max_dist_m + kEps) / q_)) + 1;
  values_.reserve(static_cast<std::size_t>(k_max - k_min_ + 1));
  for (long k = k_min_; k <= k_max; ++k) values_.push_back(quantize(std::exp(static_cast<double>(k) * q_), 0.1));
}

}  // namespace minisim
