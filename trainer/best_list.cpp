// Best-list rules: seeded from the k best, entered only by strictly beating the minimum; a member measured again
// (an elite) pools its measurements.
#include "trainer/best_list.hpp"

#include <algorithm>
#include <stdexcept>

namespace trainer {

BestList::BestList(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("best list capacity must be at least 1");
}

void BestList::sort_() {
  std::stable_sort(items_.begin(), items_.end(), [](const Individual& a, const Individual& b) {
    if (a.fitness != b.fitness) return a.fitness > b.fitness;
    return a.id < b.id;
  });
  if (items_.size() > capacity_) items_.resize(capacity_);
}

void BestList::seed_from(const Population& pop) {
  items_.clear();
  for (const std::size_t i : rank_by_fitness(pop)) {
    if (items_.size() >= capacity_) break;
    items_.push_back(pop[i]);
  }
  sort_();
}

bool BestList::beats_minimum(double fitness) const { return !full() || fitness > min_fitness(); }

bool BestList::offer(const Individual& ind) {
  // An elite measured again is the same chromosome: pool the measurements (episode-weighted) instead of a clone.
  const auto same = std::find_if(items_.begin(), items_.end(), [&](const Individual& x) { return x.id == ind.id; });
  if (same != items_.end()) {
    pool_measurement(*same, ind.fitness, ind.episodes);
    sort_();
    return true;
  }
  if (!beats_minimum(ind.fitness)) return false;
  if (full()) items_.pop_back();
  items_.push_back(ind);
  sort_();
  return true;
}

double BestList::min_fitness() const { return items_.empty() ? 0.0 : items_.back().fitness; }

double BestList::max_fitness() const { return items_.empty() ? 0.0 : items_.front().fitness; }

void BestList::assign(std::vector<Individual> items) {
  items_ = std::move(items);
  sort_();
}

}  // namespace trainer
