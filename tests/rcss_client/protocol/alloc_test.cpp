// Steady-state decoding allocates nothing: a counting global operator new around a warmed-up decode loop.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "rcss_client/protocol/commands.hpp"
#include "rcss_client/protocol/decoder.hpp"

#if defined(__GNUC__) && !defined(__clang__)
// The replaced operators pair malloc with free; GCC's inliner cannot see that and warns at -O2 with sanitizers.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace {
std::atomic<long> g_allocations{0};  // test-only instrumentation of the global allocator
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace rcss::protocol {
namespace {

TEST(Allocation, SteadyStateCycleDecodesWithoutAllocating) {
  const std::vector<std::string> cycle = {
      "(sense_body 30 (view_mode high normal) (stamina 8000 1 130600) (speed 0 24) (head_angle 0) (kick 0) (dash 25) "
      "(turn 9) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (arm (movable 0) (expires 0) (target 0 0) "
      "(count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) (collision none) (foul  (charged 0) "
      "(card none)))",
      "(see 5 ((f c) 12.9 6 -0.258 0.1) ((f c t) 44.7 37) ((g r) 44.7 126) ((b) 22.2 5 -0.444 0) "
      "((p \"keepers\" 2) 22.2 3 -0.444 0.2 170 160) ((p \"takers\" 1) 16.4 -25 -0 0.8 48 53) ((l t) 65.4 -42))",
      "(hear 13 referee training Keepaway 1)",
      "(hear 29 56 our 1 \"0GL\")",
      "(think)",
  };
  MessageDecoder decoder;
  Message msg;
  CommandWriter writer;
  for (int warm = 0; warm < 3; ++warm)
    for (const auto& text : cycle) ASSERT_FALSE(decoder.decode(text, msg).has_value()) << text;
  writer.kick(50, 10).say("0GL").done();
  const long before = g_allocations.load();
  for (int round = 0; round < 100; ++round) {
    for (const auto& text : cycle) ASSERT_FALSE(decoder.decode(text, msg).has_value());
    writer.clear();
    writer.kick(50, 10).say("0GL").done();
  }
  EXPECT_EQ(g_allocations.load() - before, 0);

  // The counter does see allocations: a fresh decoder and message must grow their buffers.
  const long fresh_before = g_allocations.load();
  MessageDecoder fresh;
  Message fresh_msg;
  ASSERT_FALSE(fresh.decode(cycle[1], fresh_msg).has_value());
  EXPECT_GT(g_allocations.load() - fresh_before, 0);
}

}  // namespace
}  // namespace rcss::protocol
