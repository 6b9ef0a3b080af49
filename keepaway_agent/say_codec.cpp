// The say codec: fixed-point numbers in base 62 over [0-9a-zA-Z].
#include "keepaway_agent/say_codec.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace keepaway {

namespace {

constexpr std::string_view kDigits = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
constexpr int kBase = 62;
constexpr double kXMax = 60.0, kYMax = 40.0, kVMax = 3.0;
constexpr int kSelfLevels = 488;  // per coordinate: 488 * 488 <= 62^3

int digit_value(char c) {
  const auto p = kDigits.find(c);
  return p == std::string_view::npos ? -1 : static_cast<int>(p);
}

// Maps v in [-max, max] to an integer in [0, levels-1].
int quantise(double v, double max, int levels) {
  const double u = (std::clamp(v, -max, max) + max) / (2.0 * max);
  return std::clamp(static_cast<int>(std::lround(u * (levels - 1))), 0, levels - 1);
}

double dequantise(int q, double max, int levels) { return static_cast<double>(q) / (levels - 1) * 2.0 * max - max; }

void put2(std::string& s, double v, double max) {
  const int q = quantise(v, max, kBase * kBase);
  s += kDigits[static_cast<std::size_t>(q / kBase)];
  s += kDigits[static_cast<std::size_t>(q % kBase)];
}

void put1(std::string& s, double v, double max) { s += kDigits[static_cast<std::size_t>(quantise(v, max, kBase))]; }

}  // namespace

std::string encode_say(const SayInfo& info) {
  std::string s;
  s.reserve(kSayLength);
  put2(s, info.ball_pos.x, kXMax);
  put2(s, info.ball_pos.y, kYMax);
  put1(s, info.ball_vel.x, kVMax);
  put1(s, info.ball_vel.y, kVMax);
  const int self =
      quantise(info.self_pos.x, kXMax, kSelfLevels) * kSelfLevels + quantise(info.self_pos.y, kYMax, kSelfLevels);
  s += kDigits[static_cast<std::size_t>(self / (kBase * kBase))];
  s += kDigits[static_cast<std::size_t>(self / kBase % kBase)];
  s += kDigits[static_cast<std::size_t>(self % kBase)];
  const int age_and_kick = std::clamp(info.ball_age, 0, kMaxSayBallAge) * 2 + (info.kicked ? 1 : 0);
  s += kDigits[static_cast<std::size_t>(age_and_kick)];
  return s;
}

std::optional<SayInfo> decode_say(std::string_view text) {
  if (text.size() == kSayLength + 2 && text.front() == '"' && text.back() == '"') text = text.substr(1, kSayLength);
  if (text.size() != kSayLength) return std::nullopt;
  std::array<int, kSayLength> d{};
  for (std::size_t i = 0; i < kSayLength; ++i) {
    d[i] = digit_value(text[i]);
    if (d[i] < 0) return std::nullopt;
  }
  auto two = [&](std::size_t i, double max) { return dequantise(d[i] * kBase + d[i + 1], max, kBase * kBase); };
  SayInfo info;
  info.ball_pos = {two(0, kXMax), two(2, kYMax)};
  info.ball_vel = {dequantise(d[4], kVMax, kBase), dequantise(d[5], kVMax, kBase)};
  const int self = (d[6] * kBase + d[7]) * kBase + d[8];
  if (self >= kSelfLevels * kSelfLevels || d[9] > kMaxSayBallAge * 2 + 1) return std::nullopt;
  info.self_pos = {dequantise(self / kSelfLevels, kXMax, kSelfLevels),
                   dequantise(self % kSelfLevels, kYMax, kSelfLevels)};
  info.ball_age = d[9] / 2;
  info.kicked = d[9] % 2 == 1;
  return info;
}

std::optional<rcss::client::TeammateReport> teammate_report(const rcss::protocol::Hear& hear) {
  if (hear.sender != rcss::protocol::HearSender::kTeammate) return std::nullopt;
  const auto info = decode_say(hear.message);
  if (!info) return std::nullopt;
  rcss::client::TeammateReport r;
  r.unum = hear.unum;
  r.ball_pos = info->ball_pos;
  r.ball_vel = info->ball_vel;
  r.ball_age = info->ball_age;
  r.speaker_kicked = info->kicked;
  r.speaker_pos = info->self_pos;
  return r;
}

}  // namespace keepaway
