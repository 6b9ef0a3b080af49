// format_g6 writes exactly what snprintf("%g") writes: random bit patterns, quantised values, products of
// quantised values, decade and rounding boundaries, zeros, non-finite values.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "rcss_client/protocol/format_g.hpp"

namespace rcss::protocol {
namespace {

std::string printf_g(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string fast_g(double v) {
  char buf[kFormatG6Chars];
  return std::string(buf, format_g6(v, buf));
}

int mismatches(double v) { return printf_g(v) == fast_g(v) ? 0 : 1; }

TEST(FormatG6, SpecialValues) {
  EXPECT_EQ(fast_g(0.0), "0");
  EXPECT_EQ(fast_g(-0.0), "-0");
  EXPECT_EQ(fast_g(1.0), "1");
  EXPECT_EQ(fast_g(-12.5), "-12.5");
  EXPECT_EQ(fast_g(0.0001), "0.0001");
  EXPECT_EQ(fast_g(0.00001), "1e-05");
  EXPECT_EQ(fast_g(999999.4), "999999");
  EXPECT_EQ(fast_g(999999.6), "1e+06");
  EXPECT_EQ(fast_g(130600), "130600");
  EXPECT_EQ(fast_g(9.9999996), "10");
  EXPECT_EQ(fast_g(0.000099999996), "0.0001");
  EXPECT_EQ(fast_g(1234567.0), "1.23457e+06");
  for (double v : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::denorm_min(),
                   std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest()})
    EXPECT_EQ(fast_g(v), printf_g(v)) << v;
}

TEST(FormatG6, RandomBitPatternsInEveryDecade) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-7.0, 8.0);
  int bad = 0;
  for (int i = 0; i < 400000; ++i) {
    const double v = std::pow(10.0, exponent(rng)) * ((rng() & 1) ? 1.0 : -1.0);
    bad += mismatches(v);
    bad += mismatches(std::bit_cast<double>(rng()));
  }
  EXPECT_EQ(bad, 0);
}

TEST(FormatG6, QuantisedValuesAndTheirProducts) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-200.0, 200.0);
  int bad = 0;
  for (int i = 0; i < 300000; ++i) {
    const double x = u(rng);
    const double q1 = std::rint(x * 10.0) / 10.0;                                        // a distance rounded to 0.1
    const double q2 = std::rint(x / 0.02) * 0.02;                                        // a radial change step
    const double q3 = std::exp(std::rint(std::log(std::fabs(x) + 1e-3) / 0.01) * 0.01);  // log-quantised
    bad += mismatches(q1) + mismatches(q2) + mismatches(q1 * q2) + mismatches(q3) + mismatches(q3 * 0.04);
    bad += mismatches(std::rint(x)) + mismatches(x * 40.0) + mismatches(x / 7.0);
  }
  EXPECT_EQ(bad, 0);
}

TEST(FormatG6, RoundingAndDecadeBoundaries) {
  int bad = 0;
  for (int e = -6; e <= 8; ++e) {
    const double p = std::pow(10.0, e);
    for (double f : {1.0, 9.999995, 9.9999949999, 9.99999500001, 1.000005, 1.0000049999, 1.00000500001, 5.5, 2.5,
                     1.234565, 1.234575, 9.999994999999}) {
      double v = f * p;
      for (int k = 0; k < 40; ++k) {
        bad += mismatches(v) + mismatches(-v);
        v = std::nextafter(v, 0.0);
      }
      v = f * p;
      for (int k = 0; k < 40; ++k) {
        bad += mismatches(v) + mismatches(-v);
        v = std::nextafter(v, 1e300);
      }
    }
  }
  // Every multiple of 0.5 units in the 7th digit around a few magnitudes (the exact ties of the rounding).
  for (double base : {1.0, 12.0, 345.0, 0.001, 100000.0}) {
    for (int k = 0; k < 20000; ++k) bad += mismatches(base + k * base * 5e-7);
  }
  EXPECT_EQ(bad, 0);
}

TEST(FormatG6, AppendsToAString) {
  std::string s = "x ";
  append_g6(s, 3.25);
  append_g6(s, -0.5);
  EXPECT_EQ(s, "x 3.25-0.5");
}

}  // namespace
}  // namespace rcss::protocol

namespace rcss::protocol {
namespace {

/// What a reader of format_g6's text gets back (from_chars rounds correctly, as the decoder does).
double read_back(double v) {
  char buf[kFormatG6Chars];
  char* end = format_g6(v, buf);
  double out = 0.0;
  std::from_chars(buf, end, out);
  return out;
}

int value_mismatches(double v) {
  const double a = g6_value(v), b = read_back(v);
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ? 0 : 1;
}

TEST(G6Value, IsTheValueTheTextReadsBackAsBitForBit) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> exponent(-7.0, 8.0), u(-200.0, 200.0);
  int bad = 0;
  for (int i = 0; i < 300000; ++i) {
    const double v = std::pow(10.0, exponent(rng)) * ((rng() & 1) ? 1.0 : -1.0);
    const double x = u(rng);
    bad +=
        value_mismatches(v) + value_mismatches(std::rint(x * 10.0) / 10.0) + value_mismatches(std::rint(x / 0.1) * 0.1);
    bad += value_mismatches(std::exp(std::rint(std::log(std::fabs(x) + 1e-3) / 0.01) * 0.01));
    bad += value_mismatches(std::rint(x)) + value_mismatches(x / 7.0);
  }
  for (double v : {0.0, -0.0, 1.0, -12.5, 0.0001, 0.00001, 999999.4, 999999.6, 130600.0, 9.9999996, 1234567.0, 3e-5})
    bad += value_mismatches(v);
  EXPECT_EQ(bad, 0);
  EXPECT_TRUE(std::signbit(g6_value(-0.0)));
}

}  // namespace
}  // namespace rcss::protocol
