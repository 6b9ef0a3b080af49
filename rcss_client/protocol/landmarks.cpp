// The table of rcssserver's 53 flags, 2 goals and 4 lines with their positions (rcssserver's field frame, y down).
#include "rcss_client/protocol/landmarks.hpp"

#include <array>

namespace rcss::protocol {
namespace {

constexpr double kHalfL = kPitchLength / 2.0;          // 52.5
constexpr double kHalfW = kPitchWidth / 2.0;           // 34
constexpr double kOutX = kHalfL + kPitchMargin;        // 57.5
constexpr double kOutY = kHalfW + kPitchMargin;        // 39
constexpr double kPenX = kHalfL - kPenaltyAreaLength;  // 36
constexpr double kPenY = kPenaltyAreaWidth / 2.0;      // 20.16
constexpr double kGoalY = kGoalWidth / 2.0;            // 7.01

constexpr std::array<Landmark, kLandmarkCount> kTable = {{
    {"f c", {0.0, 0.0}, false},
    {"f c t", {0.0, -kHalfW}, false},
    {"f c b", {0.0, kHalfW}, false},
    {"f l t", {-kHalfL, -kHalfW}, false},
    {"f l b", {-kHalfL, kHalfW}, false},
    {"f r t", {kHalfL, -kHalfW}, false},
    {"f r b", {kHalfL, kHalfW}, false},
    {"f p l t", {-kPenX, -kPenY}, false},
    {"f p l c", {-kPenX, 0.0}, false},
    {"f p l b", {-kPenX, kPenY}, false},
    {"f p r t", {kPenX, -kPenY}, false},
    {"f p r c", {kPenX, 0.0}, false},
    {"f p r b", {kPenX, kPenY}, false},
    {"f g l t", {-kHalfL, -kGoalY}, false},
    {"f g l b", {-kHalfL, kGoalY}, false},
    {"f g r t", {kHalfL, -kGoalY}, false},
    {"f g r b", {kHalfL, kGoalY}, false},
    {"f t 0", {0.0, -kOutY}, false},
    {"f t l 10", {-10.0, -kOutY}, false},
    {"f t l 20", {-20.0, -kOutY}, false},
    {"f t l 30", {-30.0, -kOutY}, false},
    {"f t l 40", {-40.0, -kOutY}, false},
    {"f t l 50", {-50.0, -kOutY}, false},
    {"f t r 10", {10.0, -kOutY}, false},
    {"f t r 20", {20.0, -kOutY}, false},
    {"f t r 30", {30.0, -kOutY}, false},
    {"f t r 40", {40.0, -kOutY}, false},
    {"f t r 50", {50.0, -kOutY}, false},
    {"f b 0", {0.0, kOutY}, false},
    {"f b l 10", {-10.0, kOutY}, false},
    {"f b l 20", {-20.0, kOutY}, false},
    {"f b l 30", {-30.0, kOutY}, false},
    {"f b l 40", {-40.0, kOutY}, false},
    {"f b l 50", {-50.0, kOutY}, false},
    {"f b r 10", {10.0, kOutY}, false},
    {"f b r 20", {20.0, kOutY}, false},
    {"f b r 30", {30.0, kOutY}, false},
    {"f b r 40", {40.0, kOutY}, false},
    {"f b r 50", {50.0, kOutY}, false},
    {"f l 0", {-kOutX, 0.0}, false},
    {"f l t 10", {-kOutX, -10.0}, false},
    {"f l t 20", {-kOutX, -20.0}, false},
    {"f l t 30", {-kOutX, -30.0}, false},
    {"f l b 10", {-kOutX, 10.0}, false},
    {"f l b 20", {-kOutX, 20.0}, false},
    {"f l b 30", {-kOutX, 30.0}, false},
    {"f r 0", {kOutX, 0.0}, false},
    {"f r t 10", {kOutX, -10.0}, false},
    {"f r t 20", {kOutX, -20.0}, false},
    {"f r t 30", {kOutX, -30.0}, false},
    {"f r b 10", {kOutX, 10.0}, false},
    {"f r b 20", {kOutX, 20.0}, false},
    {"f r b 30", {kOutX, 30.0}, false},
    {"g l", {-kHalfL, 0.0}, true},
    {"g r", {kHalfL, 0.0}, true},
}};

constexpr std::array<std::uint64_t, kLandmarkCount> make_keys() {
  std::array<std::uint64_t, kLandmarkCount> keys{};
  for (std::size_t i = 0; i < kLandmarkCount; ++i) keys[i] = landmark_key(kTable[i].name);
  return keys;
}
constexpr std::array<std::uint64_t, kLandmarkCount> kKeys = make_keys();

// An open-addressing hash of the keys (128 slots, linear probing), built at compile time.
constexpr std::size_t kSlots = 128;
constexpr std::uint8_t kEmpty = 0xff;
constexpr std::size_t slot_of(std::uint64_t key) {
  return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 57);
}
constexpr std::array<std::uint8_t, kSlots> make_slots() {
  std::array<std::uint8_t, kSlots> slots{};
  for (auto& s : slots) s = kEmpty;
  for (std::size_t i = 0; i < kLandmarkCount; ++i) {
    std::size_t s = slot_of(kKeys[i]);
    while (slots[s] != kEmpty) s = (s + 1) % kSlots;
    slots[s] = static_cast<std::uint8_t>(i);
  }
  return slots;
}
constexpr std::array<std::uint8_t, kSlots> kSlotTable = make_slots();

static_assert(kTable[kGoalLeft].name == "g l" && kTable[kGoalRight].name == "g r");

constexpr std::array<FieldLine, 4> kLines = {{
    {"l l", {-kHalfL, -kHalfW}, {-kHalfL, kHalfW}, true},
    {"l r", {kHalfL, -kHalfW}, {kHalfL, kHalfW}, true},
    {"l t", {-kHalfL, -kHalfW}, {kHalfL, -kHalfW}, false},
    {"l b", {-kHalfL, kHalfW}, {kHalfL, kHalfW}, false},
}};

}  // namespace

std::span<const Landmark> landmarks() { return kTable; }

const Landmark& landmark(LandmarkId id) { return kTable[id]; }

std::optional<LandmarkId> find_landmark_key(std::uint64_t key) {
  if (key == 0) return std::nullopt;
  for (std::size_t s = slot_of(key);; s = (s + 1) % kSlots) {
    const std::uint8_t id = kSlotTable[s];
    if (id == kEmpty) return std::nullopt;
    if (kKeys[id] == key) return static_cast<LandmarkId>(id);
  }
}

std::optional<LandmarkId> find_landmark(std::string_view name) { return find_landmark_key(landmark_key(name)); }

std::span<const FieldLine> field_lines() { return kLines; }

}  // namespace rcss::protocol
