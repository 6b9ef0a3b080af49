// duration_stats: one pass for the mean, one for the spread.
#include "trainer/duration_stats.hpp"

#include <cmath>

namespace trainer {

DurationStats duration_stats(const std::vector<double>& d) {
  DurationStats s;
  s.episodes = static_cast<int>(d.size());
  if (d.empty()) return s;
  double sum = 0.0;
  for (double x : d) sum += x;
  s.mean_s = sum / static_cast<double>(d.size());
  if (d.size() > 1) {
    double sq = 0.0;
    for (double x : d) sq += (x - s.mean_s) * (x - s.mean_s);
    s.std_s = std::sqrt(sq / static_cast<double>(d.size() - 1));
    s.ci95_s = 1.96 * s.std_s / std::sqrt(static_cast<double>(d.size()));
  }
  return s;
}

}  // namespace trainer
