// to_double's fast decimal path gives bit-identical results to std::from_chars, and refuses what it must.
#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <random>
#include <string>

#include "rcss_client/protocol/sexpr.hpp"

namespace rcss::protocol {
namespace {

std::optional<double> parse_atom(const std::string& text) {
  SNode n;
  n.kind = SNode::Kind::kAtom;
  n.text = text;
  return to_double(n);
}

double reference(const std::string& text) {
  double v = 0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

TEST(Numbers, FastPathMatchesFromChars) {
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<int> digits(1, 17), frac(0, 17), sign(0, 1), digit(0, 9);
  for (int i = 0; i < 200000; ++i) {
    std::string s = sign(rng) ? "-" : "";
    const int d = digits(rng), f = frac(rng);
    for (int k = 0; k < d; ++k) s += static_cast<char>('0' + digit(rng));
    if (f > 0) {
      s += '.';
      for (int k = 0; k < f; ++k) s += static_cast<char>('0' + digit(rng));
    }
    const auto v = parse_atom(s);
    ASSERT_TRUE(v.has_value()) << s;
    const double r = reference(s);
    ASSERT_EQ(std::signbit(*v), std::signbit(r)) << s;
    ASSERT_EQ(*v, r) << s;
  }
}

TEST(Numbers, Forms) {
  EXPECT_EQ(parse_atom("-0.444").value(), -0.444);
  EXPECT_EQ(parse_atom("130600").value(), 130600.0);
  EXPECT_EQ(parse_atom("+2.5").value(), 2.5);
  EXPECT_EQ(parse_atom("1e-05").value(), 1e-05);
  EXPECT_EQ(parse_atom("0.000501234").value(), 0.000501234);
  EXPECT_TRUE(std::signbit(parse_atom("-0").value()));
  for (const char* bad :
       {"-", ".", "+", "1.2.3", "--1", "1-", "nan", "inf", "-inf", "1e999", "0x10", "1,5", "+-1", "a"})
    EXPECT_FALSE(parse_atom(bad).has_value()) << bad;
}

}  // namespace
}  // namespace rcss::protocol
