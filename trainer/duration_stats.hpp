// DurationStats: mean, standard deviation and 95 % CI of episode durations, for every table the trainer prints.
#pragma once

#include <vector>

namespace trainer {

/// Mean, standard deviation (n - 1) and 95 % CI half-width (normal approximation) of episode durations.
struct DurationStats {
  int episodes = 0;
  double mean_s = 0.0;
  double std_s = 0.0;
  double ci95_s = 0.0;
};
DurationStats duration_stats(const std::vector<double>& durations_s);

}  // namespace trainer
