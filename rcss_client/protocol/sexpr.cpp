// The s-expression parser: one pass, no allocation per token once the document's arena has grown.
#include "rcss_client/protocol/sexpr.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string>

namespace rcss::protocol {
namespace {

constexpr std::uint8_t kSpace = 1, kEndsAtom = 2;
constexpr std::array<std::uint8_t, 256> make_classes() {
  std::array<std::uint8_t, 256> t{};
  for (unsigned char c : {' ', '\t', '\n', '\r'}) t[c] = kSpace | kEndsAtom;
  for (unsigned char c : {'(', ')', '"', '\0'}) t[c] = kEndsAtom;
  return t;
}
constexpr std::array<std::uint8_t, 256> kClasses = make_classes();

bool is_space(char c) { return (kClasses[static_cast<unsigned char>(c)] & kSpace) != 0; }
bool ends_atom(char c) { return (kClasses[static_cast<unsigned char>(c)] & kEndsAtom) != 0; }

}  // namespace

const SNode* SDocument::child(const SNode& list, std::uint32_t i) const {
  std::uint32_t idx = list.first_child;
  while (idx != SNode::kNone && i > 0) {
    idx = nodes_[idx].next;
    --i;
  }
  return idx == SNode::kNone ? nullptr : &nodes_[idx];
}

std::string_view SDocument::head(const SNode& list) const {
  if (!list.is_list() || list.first_child == SNode::kNone) return {};
  const SNode& h = nodes_[list.first_child];
  return h.is_atom() ? h.text : std::string_view{};
}

std::optional<DecodeError> SParser::parse(std::string_view text, SDocument& doc) {
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) text = text.substr(0, nul);
  doc.count_ = 0;
  doc.source_ = text;
  if (text.size() > kMaxMessageBytes)
    return make_error(
        ErrorKind::kTooLong, text, kMaxMessageBytes,
        "message of " + std::to_string(text.size()) + " bytes, limit " + std::to_string(kMaxMessageBytes));
  // Every node starts at its own byte, so the text's length plus the root bounds the count: written in place.
  const std::size_t n = text.size();
  if (doc.nodes_.size() < n + 1) doc.nodes_.resize(n + 1);
  SNode* const nodes = doc.nodes_.data();
  nodes[0] = SNode{SNode::Kind::kList, 0, text, SNode::kNone, SNode::kNone, 0};
  std::uint32_t count = 1;
  // The innermost open list and its last child live in locals; the stacks hold the enclosing lists' pairs.
  std::array<std::uint32_t, kMaxDepth> open_stack;
  std::array<std::uint32_t, kMaxDepth> last_stack;
  int depth = 0;
  std::uint32_t parent = 0;
  std::uint32_t last = SNode::kNone;

  auto append = [&](SNode::Kind kind, std::size_t at, std::string_view node_text) -> std::uint32_t {
    const std::uint32_t idx = count++;
    nodes[idx] = SNode{kind, static_cast<std::uint32_t>(at), node_text, SNode::kNone, SNode::kNone, 0};
    if (last == SNode::kNone)
      nodes[parent].first_child = idx;
    else
      nodes[last].next = idx;
    last = idx;
    ++nodes[parent].child_count;
    return idx;
  };
  auto fail = [&](ErrorKind kind, std::size_t at, std::string detail) {
    doc.count_ = count;
    return make_error(kind, text, at, std::move(detail));
  };

  const char* const s = text.data();
  std::size_t i = 0;
  while (i < n) {
    const char c = s[i];
    if (is_space(c)) {
      ++i;
    } else if (c == '(') {
      if (depth + 1 > kMaxDepth)
        return fail(ErrorKind::kTooDeep, i, "nesting deeper than " + std::to_string(kMaxDepth));
      const auto idx = append(SNode::Kind::kList, i, {});
      open_stack[static_cast<std::size_t>(depth)] = parent;
      last_stack[static_cast<std::size_t>(depth)] = last;
      ++depth;
      parent = idx;
      last = SNode::kNone;
      ++i;
    } else if (c == ')') {
      if (depth == 0) return fail(ErrorKind::kUnexpectedClose, i, "')' with no '(' open");
      SNode& list = nodes[parent];
      list.text = std::string_view(s + list.offset, i + 1 - list.offset);
      --depth;
      parent = open_stack[static_cast<std::size_t>(depth)];
      last = last_stack[static_cast<std::size_t>(depth)];
      ++i;
    } else if (c == '"') {
      const std::size_t close = text.find('"', i + 1);
      if (close == std::string_view::npos) return fail(ErrorKind::kUnterminatedString, i, "'\"' never closed");
      append(SNode::Kind::kString, i, std::string_view(s + i + 1, close - i - 1));
      i = close + 1;
    } else {
      std::size_t j = i + 1;
      while (j < n && !ends_atom(s[j])) ++j;
      if (depth == 0) return fail(ErrorKind::kTrailingGarbage, i, "text outside any expression");
      append(SNode::Kind::kAtom, i, std::string_view(s + i, j - i));
      i = j;
    }
  }
  doc.count_ = count;
  if (depth != 0) {
    const SNode& unclosed = nodes[parent];
    return make_error(ErrorKind::kUnbalanced, text, unclosed.offset,
                      std::to_string(depth) + " '(' not closed by the end of the message");
  }
  if (nodes[0].child_count == 0) return make_error(ErrorKind::kEmpty, text, 0, "no expression");
  return std::nullopt;
}

namespace {

/// Exact fast path for plain decimals ("-12.34", "0", "130600"): at most 15 digits and no exponent, so the digits
/// form an exact integer and one division by an exact power of ten rounds correctly, as from_chars would.
bool fast_decimal(std::string_view t, double& out) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  const char* p = t.data();
  const char* const end = p + t.size();
  const bool negative = *p == '-';
  if (negative) ++p;
  std::uint64_t mantissa = 0;
  const char* const int_begin = p;
  while (p != end && static_cast<unsigned char>(*p - '0') < 10)
    mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p++ - '0');
  const auto int_digits = p - int_begin;
  std::ptrdiff_t frac_digits = 0;
  if (p != end && *p == '.') {
    const char* const frac_begin = ++p;
    while (p != end && static_cast<unsigned char>(*p - '0') < 10)
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p++ - '0');
    frac_digits = p - frac_begin;
  }
  // Beyond 19 digits the mantissa could wrap; from_chars gives the same correctly rounded value for those.
  if (p != end || int_digits + frac_digits == 0 || int_digits + frac_digits > 19 || frac_digits > 15) return false;
  if (mantissa >= 1000000000000000ull) return false;  // more than 15 significant digits
  double v = static_cast<double>(mantissa);
  if (frac_digits > 0) v /= kPow10[frac_digits];
  out = negative ? -v : v;
  return true;
}

}  // namespace

std::optional<double> to_double(const SNode& node) {
  if (!node.is_atom() || node.text.empty()) return std::nullopt;
  std::string_view t = node.text;
  if (t.front() == '+') {
    t.remove_prefix(1);
    if (t.empty() || t.front() == '-') return std::nullopt;
  }
  if (double fast = 0.0; fast_decimal(t, fast)) return fast;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> to_int(const SNode& node) {
  if (!node.is_atom() || node.text.empty()) return std::nullopt;
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(node.text.data(), node.text.data() + node.text.size(), v);
  if (ec != std::errc() || ptr != node.text.data() + node.text.size()) return std::nullopt;
  if (v < -2147483648LL || v > 2147483647LL) return std::nullopt;
  return v;
}

}  // namespace rcss::protocol
