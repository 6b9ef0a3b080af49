// Typed reads of s-expression atoms for the decoders, each failure a DecodeError with context.
#include "rcss_client/protocol/decode_util.hpp"

namespace rcss::protocol::detail {

DecodeError error_at(const SDocument& doc, const SNode& at, ErrorKind kind, std::string_view detail) {
  return make_error(kind, doc.source(), at.offset, std::string(detail));
}

DecodeError missing(const SDocument& doc, const SNode& list, std::string_view what) {
  const std::size_t end = list.text.empty() ? list.offset : list.offset + list.text.size() - 1;
  return make_error(ErrorKind::kMissingField, doc.source(), end, "missing " + std::string(what));
}

Result read_double(const SDocument& doc, const SNode* n, const SNode& parent, std::string_view what, double& out) {
  if (n == nullptr) return missing(doc, parent, what);
  const auto v = to_double(*n);
  if (!v) return error_at(doc, *n, ErrorKind::kBadNumber, "expected a finite number for " + std::string(what));
  out = *v;
  return std::nullopt;
}

Result read_int(const SDocument& doc, const SNode* n, const SNode& parent, std::string_view what, int& out) {
  if (n == nullptr) return missing(doc, parent, what);
  const auto v = to_int(*n);
  if (!v) return error_at(doc, *n, ErrorKind::kBadNumber, "expected an integer for " + std::string(what));
  out = static_cast<int>(*v);
  return std::nullopt;
}

Result read_int_in(const SDocument& doc, const SNode* n, const SNode& parent, std::string_view what, int lo, int hi,
                   int& out) {
  int v = 0;
  if (auto e = read_int(doc, n, parent, what, v)) return e;
  if (v < lo || v > hi)
    return error_at(doc, *n, ErrorKind::kBadValue,
                    std::string(what) + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  out = v;
  return std::nullopt;
}

Result read_atom(const SDocument& doc, const SNode* n, const SNode& parent, std::string_view what,
                 std::string_view& out) {
  if (n == nullptr) return missing(doc, parent, what);
  if (!n->is_atom()) return error_at(doc, *n, ErrorKind::kBadValue, "expected a word for " + std::string(what));
  out = n->text;
  return std::nullopt;
}

Result expect_count(const SDocument& doc, const SNode& list, std::uint32_t count, std::string_view what) {
  if (list.child_count < count) return missing(doc, list, std::string(what) + " value");
  if (list.child_count > count) {
    const SNode* extra = doc.child(list, count);
    return error_at(doc, *extra, ErrorKind::kBadValue, "too many values in " + std::string(what));
  }
  return std::nullopt;
}

std::optional<Side> side_of(std::string_view text) {
  if (text == "l") return Side::kLeft;
  if (text == "r") return Side::kRight;
  return std::nullopt;
}

std::string_view rest_text(const SDocument& doc, const SNode& first, const SNode& list) {
  const std::size_t begin = first.offset;
  const std::size_t end = list.offset + list.text.size() - 1;  // the closing parenthesis
  std::string_view s = doc.source().substr(begin, end - begin);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\n' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::string_view raw_text(const SDocument& doc, const SNode& n) {
  if (n.is_string()) return doc.source().substr(n.offset, n.text.size() + 2);
  return n.text;
}

}  // namespace rcss::protocol::detail
