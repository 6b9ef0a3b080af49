// Shared helpers of the per-family decoders: typed reads of atoms with errors that carry the offset and snippet.
// Sample: reading 8000 from (stamina 8000 1 130600), or failing with "bad_number at 24: stamina".
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "rcss_client/protocol/decode_error.hpp"
#include "rcss_client/protocol/messages.hpp"
#include "rcss_client/protocol/sexpr.hpp"

namespace rcss::protocol::detail {

/// Nullopt on success, otherwise what went wrong.
using Result = std::optional<DecodeError>;

/// An error located at node `at`.
DecodeError error_at(const SDocument& doc, const SNode& at, ErrorKind kind, std::string_view detail);
/// A kMissingField error located at the closing parenthesis of `list`.
DecodeError missing(const SDocument& doc, const SNode& list, std::string_view what);

/// Reads node `n` (which may be null: a missing field of `parent`) as a finite double.
Result read_double(const SDocument& doc, const SNode* n, const SNode& parent, std::string_view what, double& out);
/// Reads node `n` as a 32-bit integer.
Result read_int(const SDocument& doc, const SNode* n, const SNode& parent, std::string_view what, int& out);
/// Reads node `n` as an integer in [lo, hi].
Result read_int_in(const SDocument& doc, const SNode* n, const SNode& parent, std::string_view what, int lo, int hi,
                   int& out);
/// Reads node `n` as an atom.
Result read_atom(const SDocument& doc, const SNode* n, const SNode& parent, std::string_view what,
                 std::string_view& out);

/// Fails unless `list` has exactly `count` children (head included).
Result expect_count(const SDocument& doc, const SNode& list, std::uint32_t count, std::string_view what);

/// The side from "l" / "r", or nullopt.
std::optional<Side> side_of(std::string_view text);

/// The verbatim source text from the start of `first` to the end of the last sibling (inside `list`).
std::string_view rest_text(const SDocument& doc, const SNode& first, const SNode& list);

/// The node's source text including the quotes of a string.
std::string_view raw_text(const SDocument& doc, const SNode& n);

}  // namespace rcss::protocol::detail
