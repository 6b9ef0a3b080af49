// printf's "%g" (precision 6) for doubles, byte for byte, without printf: the form rcssserver writes numbers in.
#pragma once

#include <string>

namespace rcss::protocol {

/// Room format_g6 needs in its buffer (chars).
inline constexpr int kFormatG6Chars = 32;

/// Writes `value` exactly as snprintf("%g") and std::to_chars(general, 6) would into `buf` (at least kFormatG6Chars
/// chars, not NUL-terminated); returns one past the last char written. Plain decimals take an exact fast path.
char* format_g6(double value, char* buf);

/// The double that reading format_g6(value) back gives (correctly rounded, as from_chars and the decoder read it),
/// without the text: what an in-process receiver of a typed message must see to match the text path bit for bit.
double g6_value(double value);

/// Appends format_g6(value) to `out`.
void append_g6(std::string& out, double value);

}  // namespace rcss::protocol
