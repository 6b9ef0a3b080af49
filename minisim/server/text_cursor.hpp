// TextCursor: builds a server message in a stack buffer with plain stores, then hands it to a string in one copy.
#pragma once

#include <charconv>
#include <cstring>
#include <string>
#include <string_view>

#include "rcss_client/protocol/format_g.hpp"

namespace minisim::server {

/// Writes a message into a stack buffer (or, when `room` exceeds it, into room reserved at the end of the string),
/// then appends it to the string: one copy instead of many small appends. `room` must bound what is written.
class TextCursor {
 public:
  static constexpr std::size_t kStackBytes = 16384;
  /// Starts writing a message of at most `room` chars, to be appended to `out`.
  TextCursor(std::string& out, std::size_t room) : out_(out) {
    if (room > kStackBytes) {
      start_ = out.size();
      out.resize(start_ + room);
      begin_ = out.data() + start_;
      in_place_ = true;
    }
    p_ = begin_;
  }
  TextCursor(const TextCursor&) = delete;
  TextCursor& operator=(const TextCursor&) = delete;
  /// Literal text.
  void lit(std::string_view text) {
    std::memcpy(p_, text.data(), text.size());
    p_ += text.size();
  }
  /// One character.
  void ch(char c) { *p_++ = c; }
  /// A number as "%g" writes it.
  void num(double v) { p_ = rcss::protocol::format_g6(v, p_); }
  /// Two numbers as "%g %g".
  void nums(double a, double b) {
    num(a);
    ch(' ');
    num(b);
  }
  /// An integer in decimal.
  void integer(int v) { p_ = std::to_chars(p_, p_ + 16, v).ptr; }
  /// " (NAME VALUE)", a sense_body counter.
  void counter(std::string_view name, int value) {
    lit(" (");
    lit(name);
    ch(' ');
    integer(value);
    ch(')');
  }
  /// Hands the text to the string.
  void finish() {
    if (in_place_)
      out_.resize(start_ + static_cast<std::size_t>(p_ - begin_));
    else
      out_.append(begin_, p_);
  }

 private:
  std::string& out_;
  char stack_[kStackBytes];  // not initialised: only the written prefix is read
  char* begin_ = stack_;
  char* p_ = nullptr;
  std::size_t start_ = 0;
  bool in_place_ = false;
};

}  // namespace minisim::server
