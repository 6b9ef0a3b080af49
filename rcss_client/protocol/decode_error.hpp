// The typed error every decoder returns: what went wrong, where, and the text around it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rcss::protocol {

/// What was wrong with a message.
enum class ErrorKind {
  kEmpty,               ///< nothing but white space
  kTooLong,             ///< longer than kMaxMessageBytes
  kTooDeep,             ///< nesting deeper than kMaxDepth
  kUnbalanced,          ///< a '(' never closed
  kUnexpectedClose,     ///< a ')' with no '(' open
  kUnterminatedString,  ///< a '"' never closed
  kTrailingGarbage,     ///< text after the last expression that is not an expression
  kUnknownMessage,      ///< a well-formed expression whose head is not a known message
  kMissingField,        ///< a required element is absent
  kBadNumber,           ///< a number that does not parse, is not finite, or is out of range
  kBadValue,            ///< an element of the wrong form
};

/// Short lower-case name of an error kind ("unbalanced", "bad_number", ...).
std::string_view error_kind_name(ErrorKind kind);

/// A decode failure with its context; never thrown, always returned.
struct DecodeError {
  ErrorKind kind = ErrorKind::kBadValue;
  std::size_t offset = 0;  ///< byte offset in the message where the fault was found
  std::string snippet;     ///< up to 40 bytes of the message around the offset, non-printables escaped
  std::string detail;      ///< what was expected, in words

  /// "bad_number at 12: expected a number for stamina near '(stamina x 1)'".
  std::string to_string() const;
};

/// Builds a DecodeError with a snippet taken from `message` around `offset`.
DecodeError make_error(ErrorKind kind, std::string_view message, std::size_t offset, std::string detail);

}  // namespace rcss::protocol
