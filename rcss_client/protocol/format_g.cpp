// The "%g" formatter: an exact fixed-notation fast path for |x| in [1e-4, 1e6), std::to_chars for the rest.
#include "rcss_client/protocol/format_g.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace rcss::protocol {
namespace {

/// 10^k for k = -4 .. 6 (doubles nearest to them: each negative power is above the exact one, so a >= kPow[k]
/// holds exactly when a >= 10^k).
constexpr double kDecades[] = {1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6};
/// Exact powers 10^0 .. 10^9.
constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

char* slow_g6(double value, char* buf) {
  return std::to_chars(buf, buf + kFormatG6Chars, value, std::chars_format::general, 6).ptr;
}

/// The six significant digits of a plain decimal: |value| = m x 10^(x-5) with m in [1e5, 1e6), x in [-4, 5], or false
/// where %g takes another form (0, whole numbers, exponents, NaN, inf) or the rounding is too close to call.
bool g6_digits(double a, std::uint32_t& m, int& x) {
  if (!(a >= 1e-4 && a < 1e6)) return false;
  if (const auto w = static_cast<std::uint32_t>(a); static_cast<double>(w) == a) return false;
  int k = 0;
  while (a >= kDecades[k + 1]) ++k;
  x = k - 4;  // decimal exponent: 10^x <= a < 10^(x+1)
  // The six significant digits: a * 10^(5-x) with one rounding (an exact power of ten), so within 1.2e-10 of the
  // exact product; when the fraction is that close to one half, round-to-nearest is left to to_chars.
  const double scaled = a * kPow10[5 - x];
  const double whole = static_cast<double>(static_cast<std::uint32_t>(scaled));  // floor: scaled is in [1e5, 1e6]
  const double frac = scaled - whole;
  if (std::fabs(frac - 0.5) < 1e-6 || whole < 1e5) return false;
  m = static_cast<std::uint32_t>(whole) + (frac > 0.5 ? 1u : 0u);
  if (m >= 1000000u) {  // rounded up to the next decade
    if (x == 5) return false;
    m = 100000u;
    ++x;
  }
  return true;
}

}  // namespace

char* format_g6(double value, char* buf) {
  const double a = std::fabs(value);
  if (a == 0.0) {
    if (std::signbit(value)) *buf++ = '-';
    *buf++ = '0';
    return buf;
  }
  std::uint32_t m = 0;
  int x = 0;
  if (!g6_digits(a, m, x)) {
    // Whole numbers below 1e6 print as their digits; the rest (exponent forms, near-ties) as to_chars does.
    if (const auto w = static_cast<std::uint32_t>(a); a < 1e6 && static_cast<double>(w) == a) {
      if (std::signbit(value)) *buf++ = '-';
      return std::to_chars(buf, buf + kFormatG6Chars - 1, w).ptr;
    }
    return slow_g6(value, buf);
  }
  char digits[6];
  for (int i = 5; i >= 0; --i) {
    digits[i] = static_cast<char>('0' + m % 10u);
    m /= 10u;
  }
  int last = 5;  // trailing zeros of the fraction are dropped, as %g does
  const int int_digits = x >= 0 ? x + 1 : 0;
  while (last >= int_digits && digits[last] == '0') --last;
  if (std::signbit(value)) *buf++ = '-';
  if (x >= 0) {
    for (int i = 0; i < int_digits; ++i) *buf++ = digits[i];
    if (last >= int_digits) {
      *buf++ = '.';
      for (int i = int_digits; i <= last; ++i) *buf++ = digits[i];
    }
  } else {
    *buf++ = '0';
    *buf++ = '.';
    for (int i = -1; i > x; --i) *buf++ = '0';
    for (int i = 0; i <= last; ++i) *buf++ = digits[i];
  }
  return buf;
}

double g6_value(double value) {
  const double a = std::fabs(value);
  std::uint32_t m = 0;
  int x = 0;
  if (a == 0.0 || (a < 1e6 && static_cast<double>(static_cast<std::uint32_t>(a)) == a))
    return value;  // "0", "-0", "12"
  if (g6_digits(a, m, x)) {
    // m x 10^(x-5) with x <= 5: one correctly rounded division of exact numbers, as reading the decimal rounds.
    const double v = x == 5 ? static_cast<double>(m) : static_cast<double>(m) / kPow10[5 - x];
    return std::signbit(value) ? -v : v;
  }
  char buf[kFormatG6Chars];
  char* const end = format_g6(value, buf);
  double v = 0.0;
  std::from_chars(buf, end, v);
  return v;
}

void append_g6(std::string& out, double value) {
  char buf[kFormatG6Chars];
  out.append(buf, format_g6(value, buf));
}

}  // namespace rcss::protocol
