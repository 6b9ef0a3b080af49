// join_gaps: SplitMix64 over the match seed, one draw per gap.
#include "keepaway_agent/join_gaps.hpp"

#include <algorithm>
#include <stdexcept>

namespace keepaway {

std::vector<int> join_gaps(std::uint64_t match_seed, int count) {
  std::vector<int> gaps;
  std::uint64_t x = match_seed ^ 0x6a6f696e67617073ULL;  // "joingaps": apart from the match's other streams
  for (int i = 0; i < count; ++i) {
    x += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    gaps.push_back(static_cast<int>(z % 3) + 1);
  }
  return gaps;
}

std::vector<int> match_join_gaps(int join_cycles, std::uint64_t match_seed, int count) {
  if (join_cycles == kSeededJoinGaps) return join_gaps(match_seed, count);
  return std::vector<int>(static_cast<std::size_t>(std::max(count, 0)), join_cycles);
}

int parse_join_cycles(const std::string& text) {
  if (text == "seeded") return kSeededJoinGaps;
  const bool digits = !text.empty() && text.size() <= 4 && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || std::stoi(text) > 1000) {
    throw std::invalid_argument("--join-cycles: '" + text + "' is neither 'seeded' nor a number of cycles 0..1000");
  }
  return std::stoi(text);
}

std::string join_cycles_name(int join_cycles) {
  return join_cycles == kSeededJoinGaps ? "seeded" : std::to_string(join_cycles);
}

}  // namespace keepaway
