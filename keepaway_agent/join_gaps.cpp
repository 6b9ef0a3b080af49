// join_gaps: SplitMix64 over the match seed, one draw per gap.
#include "keepaway_agent/join_gaps.hpp"

#include <algorithm>
#include <stdexcept>

#include "rcss_client/protocol/splitmix64.hpp"

namespace keepaway {

std::vector<int> join_gaps(std::uint64_t match_seed, int count) {
  std::vector<int> gaps;
  std::uint64_t x = match_seed ^ 0x6a6f696e67617073ULL;  // "joingaps": apart from the match's other streams
  for (int i = 0; i < count; ++i) {
    gaps.push_back(static_cast<int>(rcss::protocol::splitmix64(x) % 3) + 1);
    x += rcss::protocol::kSplitMix64Increment;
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
