// Fingerprint of a fixed-seed in-process match: the .kwy text and a hash of the server state and every agent's
// beliefs after each turn, so a speed change can be checked to leave every result bit-identical. With a third
// argument "bytes" it counts instead the datagrams and bytes the agents receive and send (from their trace log).
#include <spdlog/sinks/base_sink.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "tests/support/match_fingerprint.hpp"
#include "trainer/inprocess/in_process_match.hpp"

namespace {

/// Counts the "recv ..." and "send ..." trace lines of the agents: datagrams and payload bytes.
class ByteCounter final : public spdlog::sinks::base_sink<spdlog::details::null_mutex> {
 public:
  long recv_n = 0, recv_bytes = 0, send_n = 0, send_bytes = 0;

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    const std::string_view t(msg.payload.data(), msg.payload.size());
    if (t.starts_with("recv "))
      ++recv_n, recv_bytes += static_cast<long>(t.size() - 5);
    else if (t.starts_with("send "))
      ++send_n, send_bytes += static_cast<long>(t.size() - 5);
  }
  void flush_() override {}
};

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::printf(
        "usage: speed_fingerprint [SEED=42] [TURNS=3000] [bytes|text]\n"
        "  plays a fixed-seed in-process 3v2 match for TURNS lockstep turns and prints its .kwy lines and a hash\n"
        "  of the server state and every agent's beliefs after each turn (compare two builds' outputs with cmp);\n"
        "  with 'bytes', prints the datagrams and bytes the agents receive and send per cycle instead; with 'text',\n"
        "  sees and sense_bodies go to the agents as text (the reference path), not as decoded records.\n");
    return 0;
  }
  const std::uint64_t seed = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 42;
  const long turns = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 3000;
  trainer::inprocess::MatchOptions o;
  o.setup.seed = seed;
  const bool bytes = argc > 3 && std::strcmp(argv[3], "bytes") == 0;
  o.typed_messages = !(argc > 3 && std::strcmp(argv[3], "text") == 0) && !bytes;
  auto counter = std::make_shared<ByteCounter>();
  if (bytes) {
    o.logger = std::make_shared<spdlog::logger>("count", counter);
    o.logger->set_level(spdlog::level::trace);
  }
  trainer::inprocess::InProcessMatch m(std::move(o));
  ka::test::Fnv f;
  for (long t = 0; t < turns; ++t) {
    m.advance();
    ka::test::add_turn(f, m);
  }
  if (bytes) {
    const double c = static_cast<double>(m.cycles());
    std::printf("per cycle: received %.1f datagrams %.0f bytes, sent %.1f datagrams %.0f bytes (%lld cycles)\n",
                counter->recv_n / c, counter->recv_bytes / c, counter->send_n / c, counter->send_bytes / c,
                static_cast<long long>(m.cycles()));
    return 0;
  }
  std::printf("%s", m.kwy_text().c_str());
  std::printf("cycles %lld episodes %zu hash %016llx\n", static_cast<long long>(m.cycles()), m.episodes().size(),
              static_cast<unsigned long long>(f.h));
  return 0;
}
