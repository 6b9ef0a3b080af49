// MessageDecoder: one server datagram's text -> a typed Message, reusing its buffers so steady-state decoding allocates
// nothing. Sample: (see 12 ((f c) 10.2 -3) ((b) 5 0 0.1 2) ((p "Takers" 1) 6 0 0 0 118 118)) -> See
#pragma once

#include <optional>
#include <string_view>

#include "rcss_client/protocol/decode_error.hpp"
#include "rcss_client/protocol/messages.hpp"
#include "rcss_client/protocol/sexpr.hpp"

namespace rcss::protocol {

/// Decodes server messages (player, trainer and online coach, protocol v12-v19). Not thread-safe; one per receive loop.
/// Pass the same Message to every call: the decoder keeps the buffers of See, SeeGlobal and Hear records
/// between calls, so alternating sense_body / see / hear / think allocates nothing once warmed up.
class MessageDecoder {
 public:
  /// Decodes one message (a trailing NUL and anything after it are ignored). Returns nullopt on success;
  /// on error `out` holds an unspecified value of some alternative and must not be used.
  std::optional<DecodeError> decode(std::string_view text, Message& out);

  /// The parse of the last decoded text (valid while that text lives), e.g. to log or inspect raw fields.
  const SDocument& document() const { return doc_; }

 private:
  template <typename T>
  T& prepare(Message& out);
  void stash(Message& out);

  SParser parser_;
  SDocument doc_;
  See see_cache_;
  SeeGlobal see_global_cache_;
  Hear hear_cache_;
};

/// The message's wire name ("see", "sense_body", "hear", "init", ...), for logs and counters.
std::string_view message_name(const Message& msg);

}  // namespace rcss::protocol
