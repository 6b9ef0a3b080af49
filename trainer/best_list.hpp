// The best list of the three-phase GA: the k best chromosomes seen so far, each measured with N_B episodes.
#pragma once

#include <cstddef>
#include <vector>

#include "trainer/population.hpp"

namespace trainer {

/// At most `capacity` individuals, kept sorted best first (ties: lower id first).
class BestList {
 public:
  /// An empty list holding at most `capacity` (>= 1) individuals.
  explicit BestList(std::size_t capacity);

  /// Fills the list with the `capacity` best of `pop` (pre-evolution).
  void seed_from(const Population& pop);
  /// Whether a fitness strictly beats the list's minimum (always true while the list is not full).
  bool beats_minimum(double fitness) const;
  /// Inserts `ind` if it beats the minimum, dropping the worst when full; returns whether it entered. A member with
  /// the same id (an elite measured again) is not duplicated: its fitness becomes the episode-weighted mean.
  bool offer(const Individual& ind);

  /// Lowest fitness in the list, s (0 when empty).
  double min_fitness() const;
  /// Highest fitness in the list, s (0 when empty).
  double max_fitness() const;
  std::size_t capacity() const { return capacity_; }
  std::size_t size() const { return items_.size(); }
  bool full() const { return items_.size() >= capacity_; }
  /// Members, best first.
  const std::vector<Individual>& items() const { return items_; }
  /// Replaces the members (checkpoint restore); sorts and truncates to capacity.
  void assign(std::vector<Individual> items);

 private:
  void sort_();
  std::size_t capacity_;
  std::vector<Individual> items_;
};

}  // namespace trainer
