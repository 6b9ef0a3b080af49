// S-expression tokenizer and parser over std::string_view, as the soccer server's messages use them.
// Sample: (see 12 ((f c) 10.2 -3) ((b) 5 0 0.1 2) ((p "Takers" 1) 6 0 0 0 118 118))
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "rcss_client/protocol/decode_error.hpp"

namespace rcss::protocol {

inline constexpr std::size_t kMaxMessageBytes = 32 * 1024;  ///< longer messages are refused
inline constexpr int kMaxDepth = 32;                        ///< deeper nesting is refused

/// One node of a parsed expression: a list, a bare atom or a double-quoted string.
struct SNode {
  enum class Kind : std::uint8_t { kList, kAtom, kString };
  static constexpr std::uint32_t kNone = 0xffffffffu;

  Kind kind = Kind::kList;
  std::uint32_t offset = 0;           ///< byte offset of the node in the source
  std::string_view text;              ///< atom text, string contents (no quotes), or the whole list with parens
  std::uint32_t first_child = kNone;  ///< lists only
  std::uint32_t next = kNone;         ///< next sibling
  std::uint32_t child_count = 0;      ///< lists only

  bool is_list() const { return kind == Kind::kList; }
  bool is_atom() const { return kind == Kind::kAtom; }
  bool is_string() const { return kind == Kind::kString; }
};

/// A parsed message: a flat arena of nodes that views the source text (which must outlive it).
/// Node 0 is a virtual list holding every top-level expression. Reuse one document to avoid allocation.
class SDocument {
 public:
  const SNode& root() const { return nodes_.front(); }
  const SNode& node(std::uint32_t index) const { return nodes_[index]; }
  std::string_view source() const { return source_; }
  std::size_t size() const { return count_; }

  /// The child at position `i` of a list, or nullptr.
  const SNode* child(const SNode& list, std::uint32_t i) const;
  /// The first top-level expression, or nullptr.
  const SNode* first() const { return child(root(), 0); }
  /// The next sibling, or nullptr.
  const SNode* next(const SNode& n) const { return n.next == SNode::kNone ? nullptr : &nodes_[n.next]; }
  /// The first child, or nullptr.
  const SNode* first_child(const SNode& n) const {
    return n.first_child == SNode::kNone ? nullptr : &nodes_[n.first_child];
  }
  /// The head atom of a list ("see" in (see ...)), or empty.
  std::string_view head(const SNode& list) const;

 private:
  friend class SParser;
  std::vector<SNode> nodes_;  // grown to one node per source byte (an upper bound), only ever grows
  std::size_t count_ = 0;     // nodes in use
  std::string_view source_;
};

/// Parses text into an SDocument. Stops at the first NUL byte, as the server's C strings do.
class SParser {
 public:
  /// Parses `text` into `doc`; returns the error, or nullopt on success.
  std::optional<DecodeError> parse(std::string_view text, SDocument& doc);
};

/// An atom as a finite double, or nullopt (NaN, inf, junk and out-of-range values are refused).
std::optional<double> to_double(const SNode& node);
/// An atom as an integer in [-2^31, 2^31), or nullopt.
std::optional<std::int64_t> to_int(const SNode& node);

}  // namespace rcss::protocol
