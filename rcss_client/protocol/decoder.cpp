// MessageDecoder: parses the text, picks the family by the head word and decodes into the reused record.
#include "rcss_client/protocol/decoder.hpp"

#include <string>
#include <type_traits>

#include "rcss_client/protocol/decode_families.hpp"

namespace rcss::protocol {

void MessageDecoder::stash(Message& out) {
  if (auto* see = std::get_if<See>(&out))
    see_cache_ = std::move(*see);
  else if (auto* glob = std::get_if<SeeGlobal>(&out))
    see_global_cache_ = std::move(*glob);
  else if (auto* hear = std::get_if<Hear>(&out))
    hear_cache_ = std::move(*hear);
}

template <typename T>
T& MessageDecoder::prepare(Message& out) {
  if (auto* same = std::get_if<T>(&out)) return *same;
  stash(out);
  if constexpr (std::is_same_v<T, See>)
    return out.emplace<See>(std::move(see_cache_));
  else if constexpr (std::is_same_v<T, SeeGlobal>)
    return out.emplace<SeeGlobal>(std::move(see_global_cache_));
  else if constexpr (std::is_same_v<T, Hear>)
    return out.emplace<Hear>(std::move(hear_cache_));
  else
    return out.emplace<T>();
}

std::optional<DecodeError> MessageDecoder::decode(std::string_view text, Message& out) {
  if (auto err = parser_.parse(text, doc_)) return err;
  const SNode& root = doc_.root();
  const SNode* msg = doc_.first();
  if (root.child_count > 1) {
    const SNode* extra = doc_.next(*msg);
    return detail::error_at(doc_, *extra, ErrorKind::kTrailingGarbage, "more than one message in the text");
  }
  if (!msg->is_list()) return detail::error_at(doc_, *msg, ErrorKind::kBadValue, "a message must be a list");
  const std::string_view head = doc_.head(*msg);
  if (head.empty()) return detail::error_at(doc_, *msg, ErrorKind::kUnknownMessage, "a message starts with its name");

  using namespace detail;
  switch (head.front()) {
    case 's':
      if (head == "see") return decode_see(doc_, *msg, prepare<See>(out));
      if (head == "sense_body") return decode_sense_body(doc_, *msg, prepare<SenseBody>(out));
      if (head == "see_global") return decode_see_global(doc_, *msg, prepare<SeeGlobal>(out));
      if (head == "server_param") return decode_server_param(doc_, *msg, prepare<ServerParamMsg>(out));
      if (head == "score") return decode_score(doc_, *msg, prepare<Score>(out));
      break;
    case 'h':
      if (head == "hear") return decode_hear(doc_, *msg, prepare<Hear>(out));
      break;
    case 't':
      if (head == "think") return decode_think(doc_, *msg, prepare<Think>(out));
      break;
    case 'i':
      if (head == "init") {
        if (is_coach_init_ok(doc_, *msg)) return decode_coach_init_ok(doc_, *msg, prepare<CoachInitOk>(out));
        return decode_init_reply(doc_, *msg, prepare<InitReply>(out));
      }
      break;
    case 'r':
      if (head == "reconnect") {
        if (is_coach_init_ok(doc_, *msg)) return decode_coach_init_ok(doc_, *msg, prepare<CoachInitOk>(out));
        return decode_init_reply(doc_, *msg, prepare<InitReply>(out));
      }
      break;
    case 'p':
      if (head == "player_type") return decode_player_type(doc_, *msg, prepare<PlayerTypeMsg>(out));
      if (head == "player_param") return decode_player_param(doc_, *msg, prepare<PlayerParamMsg>(out));
      break;
    case 'o':
      if (head == "ok") return decode_ok(doc_, *msg, prepare<Ok>(out));
      break;
    case 'e':
      if (head == "error") return decode_error_msg(doc_, *msg, prepare<Error>(out));
      break;
    case 'w':
      if (head == "warning") return decode_warning(doc_, *msg, prepare<Warning>(out));
      break;
    case 'c':
      if (head == "change_player_type") return decode_change_player_type(doc_, *msg, prepare<ChangePlayerType>(out));
      break;
    default: break;
  }
  return error_at(doc_, *doc_.first_child(*msg), ErrorKind::kUnknownMessage,
                  "unknown message '" + std::string(head.substr(0, 32)) + "'");
}

std::string_view message_name(const Message& msg) {
  struct Namer {
    std::string_view operator()(const InitReply& r) const { return r.reconnect ? "reconnect" : "init"; }
    std::string_view operator()(const CoachInitOk&) const { return "init"; }
    std::string_view operator()(const ServerParamMsg&) const { return "server_param"; }
    std::string_view operator()(const PlayerParamMsg&) const { return "player_param"; }
    std::string_view operator()(const PlayerTypeMsg&) const { return "player_type"; }
    std::string_view operator()(const SenseBody&) const { return "sense_body"; }
    std::string_view operator()(const See&) const { return "see"; }
    std::string_view operator()(const Hear&) const { return "hear"; }
    std::string_view operator()(const Think&) const { return "think"; }
    std::string_view operator()(const Ok&) const { return "ok"; }
    std::string_view operator()(const Error&) const { return "error"; }
    std::string_view operator()(const Warning&) const { return "warning"; }
    std::string_view operator()(const SeeGlobal&) const { return "see_global"; }
    std::string_view operator()(const ChangePlayerType&) const { return "change_player_type"; }
    std::string_view operator()(const Score&) const { return "score"; }
  };
  return std::visit(Namer{}, msg);
}

}  // namespace rcss::protocol
