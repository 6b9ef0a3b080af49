// Google Benchmark: decoding a typical classic-keepaway see (360-degree vision) and sense_body, and writing commands.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rcss_client/protocol/commands.hpp"
#include "rcss_client/protocol/decoder.hpp"

namespace {

using rcss::protocol::CommandWriter;
using rcss::protocol::Message;
using rcss::protocol::MessageDecoder;

/// The server lines of ut_keeper1_proxy.txt whose message starts with `head`, in file order.
std::vector<std::string> proxy_lines(std::string_view head) {
  std::ifstream in(std::string(KA_TEST_DATA_DIR) + "/transcripts/rcssserver15/ground_truth_ut/ut_keeper1_proxy.txt");
  if (!in) throw std::runtime_error("cannot open ut_keeper1_proxy.txt under " KA_TEST_DATA_DIR);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 3 || line[0] != '<') continue;
    const auto sp = line.find(' ', 2);
    if (sp == std::string::npos) continue;
    std::string msg = line.substr(sp + 1);
    if (msg.starts_with(head)) out.push_back(std::move(msg));
  }
  return out;
}

/// The see of median length: a typical 360-degree see of the classic keepaway set-up.
const std::string& typical_see() {
  static const std::string see = [] {
    auto sees = proxy_lines("(see ");
    std::sort(sees.begin(), sees.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
    return sees.at(sees.size() / 2);
  }();
  return see;
}

const std::string& typical_sense_body() {
  static const std::string sb = proxy_lines("(sense_body ").at(100);
  return sb;
}

void decode_loop(benchmark::State& state, const std::vector<const std::string*>& msgs) {
  MessageDecoder decoder;
  Message msg;
  std::size_t bytes = 0, i = 0;
  for (auto _ : state) {
    const std::string& text = *msgs[i];
    if (++i == msgs.size()) i = 0;
    auto err = decoder.decode(text, msg);
    if (err) state.SkipWithError(err->to_string().c_str());
    benchmark::DoNotOptimize(msg);
    bytes += text.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

void BM_DecodeSee(benchmark::State& state) {
  state.SetLabel(std::to_string(typical_see().size()) + " B");
  decode_loop(state, {&typical_see()});
}
BENCHMARK(BM_DecodeSee);

void BM_DecodeSenseBody(benchmark::State& state) {
  state.SetLabel(std::to_string(typical_sense_body().size()) + " B");
  decode_loop(state, {&typical_sense_body()});
}
BENCHMARK(BM_DecodeSenseBody);

/// A cycle's stream into one Message: sense_body, see, think (the see's buffers are reused through the switch).
void BM_DecodeCycleMix(benchmark::State& state) {
  static const std::string think = "(think)";
  decode_loop(state, {&typical_sense_body(), &typical_see(), &think});
}
BENCHMARK(BM_DecodeCycleMix);

/// Every see of the UT game in turn (1374 sees, real variety).
void BM_DecodeAllUtSees(benchmark::State& state) {
  static const std::vector<std::string> sees = proxy_lines("(see ");
  std::vector<const std::string*> ptrs;
  for (const auto& s : sees) ptrs.push_back(&s);
  decode_loop(state, ptrs);
}
BENCHMARK(BM_DecodeAllUtSees);

void BM_ParseSeeOnly(benchmark::State& state) {
  rcss::protocol::SParser parser;
  rcss::protocol::SDocument doc;
  const std::string& see = typical_see();
  for (auto _ : state) {
    auto err = parser.parse(see, doc);
    benchmark::DoNotOptimize(err);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * see.size()));
}
BENCHMARK(BM_ParseSeeOnly);

/// A keeper's typical cycle of commands: (kick ..)(turn_neck ..)(say "..") then (done).
void BM_WriteCycleCommands(benchmark::State& state) {
  CommandWriter w;
  double x = 0.0;
  for (auto _ : state) {
    w.clear();
    w.kick(57.3 + x, -12.25).turn_neck(30).say("0GL").done();
    benchmark::DoNotOptimize(w.view().data());
    x += 0.001;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_WriteCycleCommands);

}  // namespace
