// Formatting of decode errors with a printable snippet of the faulty message.
#include "rcss_client/protocol/decode_error.hpp"

#include <algorithm>
#include <cstdio>

namespace rcss::protocol {

std::string_view error_kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kEmpty: return "empty";
    case ErrorKind::kTooLong: return "too_long";
    case ErrorKind::kTooDeep: return "too_deep";
    case ErrorKind::kUnbalanced: return "unbalanced";
    case ErrorKind::kUnexpectedClose: return "unexpected_close";
    case ErrorKind::kUnterminatedString: return "unterminated_string";
    case ErrorKind::kTrailingGarbage: return "trailing_garbage";
    case ErrorKind::kUnknownMessage: return "unknown_message";
    case ErrorKind::kMissingField: return "missing_field";
    case ErrorKind::kBadNumber: return "bad_number";
    case ErrorKind::kBadValue: return "bad_value";
  }
  return "unknown";
}

std::string DecodeError::to_string() const {
  std::string out(error_kind_name(kind));
  out += " at " + std::to_string(offset);
  if (!detail.empty()) out += ": " + detail;
  out += " near '" + snippet + "'";
  return out;
}

DecodeError make_error(ErrorKind kind, std::string_view message, std::size_t offset, std::string detail) {
  constexpr std::size_t kBefore = 15, kAfter = 25;
  offset = std::min(offset, message.size());
  const std::size_t begin = offset > kBefore ? offset - kBefore : 0;
  const std::size_t end = std::min(message.size(), offset + kAfter);
  std::string snippet;
  for (std::size_t i = begin; i < end; ++i) {
    const auto c = static_cast<unsigned char>(message[i]);
    if (c >= 0x20 && c < 0x7f) {
      snippet += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      snippet += buf;
    }
  }
  return DecodeError{kind, offset, std::move(snippet), std::move(detail)};
}

}  // namespace rcss::protocol
