// Command parser: s-expressions -> cmd::ClientCommand per client kind; malformed input becomes an error reply.
#include "minisim/server/command_parser.hpp"

#include <cctype>
#include <cmath>

namespace minisim::server {
namespace {

namespace rp = rcss::protocol;
using rp::SDocument;
using rp::SNode;

constexpr std::string_view kIllegalForm = "(error illegal_command_form)";
constexpr std::string_view kUnknown = "(error unknown_command)";

/// Arguments of one command: the nodes after its head.
class Args {
 public:
  /// The arguments of `list` (everything after its head); none for an empty list or an atom.
  Args(const SDocument& doc, const SNode& list) : doc_(doc) {
    const SNode* head = list.is_list() ? doc.first_child(list) : nullptr;
    if (head == nullptr) return;
    for (const SNode* n = doc.next(*head); n != nullptr; n = doc.next(*n)) nodes_.push_back(n);
  }
  std::size_t size() const { return nodes_.size(); }
  const SNode& at(std::size_t i) const { return *nodes_[i]; }
  std::optional<double> number(std::size_t i) const {
    if (i >= nodes_.size() || !nodes_[i]->is_atom()) return std::nullopt;
    return rp::to_double(*nodes_[i]);
  }
  std::optional<int> integer(std::size_t i) const {
    auto v = number(i);
    if (!v || *v != std::floor(*v) || std::fabs(*v) > 1e9) return std::nullopt;
    return static_cast<int>(*v);
  }
  std::string_view atom(std::size_t i) const {
    if (i >= nodes_.size() || !nodes_[i]->is_atom()) return {};
    return nodes_[i]->text;
  }
  const SDocument& doc() const { return doc_; }

 private:
  const SDocument& doc_;
  std::vector<const SNode*> nodes_;
};

using Result = std::optional<cmd::ClientCommand>;

std::optional<bool> on_off(std::string_view s) {
  if (s == "on" || s == "true") return true;
  if (s == "off" || s == "false") return false;
  return std::nullopt;
}

Result parse_player(std::string_view head, const Args& a, bool& unknown) {
  const std::size_t n = a.size();
  if (head == "dash") {
    auto p = a.number(0);
    if (!p || n > 2) return std::nullopt;
    cmd::Dash d{*p, 0.0};
    if (n == 2) {
      auto dir = a.number(1);
      if (!dir) return std::nullopt;
      d.dir_deg = *dir;
    }
    return d;
  }
  if (head == "turn") {
    auto m = a.number(0);
    if (!m || n != 1) return std::nullopt;
    return cmd::Turn{*m};
  }
  if (head == "turn_neck") {
    auto m = a.number(0);
    if (!m || n != 1) return std::nullopt;
    return cmd::TurnNeck{*m};
  }
  if (head == "kick") {
    auto p = a.number(0), d = a.number(1);
    if (!p || !d || n != 2) return std::nullopt;
    return cmd::Kick{*p, *d};
  }
  if (head == "catch") {
    auto d = a.number(0);
    if (!d || n != 1) return std::nullopt;
    return cmd::Catch{*d};
  }
  if (head == "move") {
    auto x = a.number(0), y = a.number(1);
    if (!x || !y || n != 2) return std::nullopt;
    return cmd::Move{{*x, *y}};
  }
  if (head == "tackle") {
    auto p = a.number(0);
    if (!p || n > 2) return std::nullopt;
    cmd::Tackle t{*p, false};
    if (n == 2) {
      auto f = on_off(a.atom(1));
      if (!f) return std::nullopt;
      t.foul = *f;
    }
    return t;
  }
  if (head == "say") {
    if (n != 1 || a.at(0).is_list()) return std::nullopt;
    return cmd::Say{std::string(a.at(0).text)};
  }
  if (head == "pointto") {
    if (n == 1 && a.atom(0) == "off") return cmd::PointTo{true, 0, 0};
    auto d = a.number(0), dir = a.number(1);
    if (!d || !dir || n != 2) return std::nullopt;
    return cmd::PointTo{false, *d, *dir};
  }
  if (head == "attentionto") {
    if (n == 1 && a.atom(0) == "off") return cmd::AttentionTo{true, true, 0};
    auto u = a.integer(1);
    if (n != 2 || !u || *u < 1 || *u > 11) return std::nullopt;
    std::string_view who = a.atom(0);
    bool our = who == "our" || who == "l";  // side letters are resolved by the session; team names as "our"
    if (who.empty() && a.at(0).is_string())
      our = true;
    else if (who.empty())
      return std::nullopt;
    if (who == "opp" || who == "r") our = false;
    return cmd::AttentionTo{false, our, *u};
  }
  if (head == "change_view") {
    if (n < 1 || n > 2) return std::nullopt;
    cmd::ChangeView v;
    const std::string_view w = a.atom(0);
    if (w == "narrow")
      v.width = rp::ViewWidth::kNarrow;
    else if (w == "normal")
      v.width = rp::ViewWidth::kNormal;
    else if (w == "wide")
      v.width = rp::ViewWidth::kWide;
    else
      return std::nullopt;
    if (n == 2) {
      const std::string_view q = a.atom(1);
      if (q == "high")
        v.quality = rp::ViewQuality::kHigh;
      else if (q == "low")
        v.quality = rp::ViewQuality::kLow;
      else
        return std::nullopt;
    }
    return v;
  }
  if (head == "change_focus") {
    auto d = a.number(0), dir = a.number(1);
    if (!d || !dir || n != 2) return std::nullopt;
    return cmd::ChangeFocus{*d, *dir};
  }
  if (head == "sense_body") return n == 0 ? Result(cmd::SenseBodyRequest{}) : std::nullopt;
  if (head == "score") return n == 0 ? Result(cmd::Score{}) : std::nullopt;
  if (head == "synch_see") return n == 0 ? Result(cmd::SynchSee{}) : std::nullopt;
  if (head == "gaze") return std::nullopt;
  unknown = true;
  return std::nullopt;
}

Result parse_common(std::string_view head, const Args& a, bool& unknown) {
  const std::size_t n = a.size();
  if (head == "done") return n == 0 ? Result(cmd::Done{}) : std::nullopt;
  if (head == "bye") return n == 0 ? Result(cmd::Bye{}) : std::nullopt;
  if (head == "compression") {
    auto l = a.integer(0);
    if (!l || n != 1 || *l < 0 || *l > 9) return std::nullopt;
    return cmd::Compression{*l};
  }
  if (head == "ear") {
    if (n < 1) return std::nullopt;
    const SNode& first = a.at(0);
    // player form: (ear (on our partial)); coach form: (ear on)
    std::string_view word = first.is_list() ? a.doc().head(first) : first.text;
    auto v = on_off(word);
    if (!v) return std::nullopt;
    cmd::Ear ear{*v, std::nullopt, std::nullopt};
    if (first.is_list()) {  // (ear (on our complete))
      Args inner(a.doc(), first);
      for (std::size_t i = 0; i < inner.size(); ++i) {
        const std::string_view opt = inner.atom(i);
        if (opt == "our" || opt == "l")
          ear.our = true;
        else if (opt == "opp" || opt == "r")
          ear.our = false;
        else if (opt == "partial")
          ear.complete = false;
        else if (opt == "complete")
          ear.complete = true;
        else if (!inner.at(i).is_string() && !(inner.at(i).is_atom() && !opt.empty()))
          return std::nullopt;
      }
    }
    return ear;
  }
  if (head == "clang") {
    if (n != 1 || !a.at(0).is_list()) return std::nullopt;
    Args ver(a.doc(), a.at(0));
    if (a.doc().head(a.at(0)) != "ver") return std::nullopt;
    auto lo = ver.integer(0), hi = ver.integer(1);
    if (!lo || !hi || ver.size() != 2) return std::nullopt;
    return cmd::Clang{*lo, *hi};
  }
  unknown = true;
  return std::nullopt;
}

Result parse_coach(ClientKind kind, std::string_view head, const Args& a, bool& unknown) {
  const std::size_t n = a.size();
  const bool trainer = kind == ClientKind::kTrainer;
  if (head == "eye") {
    auto v = on_off(a.atom(0));
    if (!v || n != 1) return std::nullopt;
    return cmd::Eye{*v};
  }
  if (head == "look") return n == 0 ? Result(cmd::Look{}) : std::nullopt;
  if (head == "team_names") return n == 0 ? Result(cmd::TeamNames{}) : std::nullopt;
  if (head == "check_ball") return n == 0 ? Result(cmd::CheckBall{}) : std::nullopt;
  if (head == "say") {
    if (n != 1) return std::nullopt;
    if (a.at(0).is_list()) {  // (say (freeform "MSG")) and other CLang forms: keep the text
      Args inner(a.doc(), a.at(0));
      if (a.doc().head(a.at(0)) == "freeform" && inner.size() == 1 && inner.at(0).is_string())
        return cmd::CoachSay{std::string(inner.at(0).text)};
      return cmd::CoachSay{std::string(a.at(0).text)};
    }
    return cmd::CoachSay{std::string(a.at(0).text)};
  }
  if (head == "change_player_type") {
    cmd::ChangePlayerType c;
    std::size_t i = 0;
    if (trainer) {
      if (n != 3 || !(a.at(0).is_atom() || a.at(0).is_string())) return std::nullopt;
      c.team = std::string(a.at(0).text);
      i = 1;
    } else if (n != 2) {
      return std::nullopt;
    }
    auto u = a.integer(i), t = a.integer(i + 1);
    if (!u || !t || *u < 1 || *u > 11 || *t < 0) return std::nullopt;
    c.unum = *u;
    c.type = *t;
    return c;
  }
  if (trainer) {
    if (head == "start") return n == 0 ? Result(cmd::Start{}) : std::nullopt;
    if (head == "recover") return n == 0 ? Result(cmd::Recover{}) : std::nullopt;
    if (head == "change_mode") {
      if (n != 1 || !a.at(0).is_atom()) return std::nullopt;
      auto mode = play_mode_from_name(a.at(0).text);
      if (!mode) return std::nullopt;
      return cmd::ChangeMode{*mode};
    }
    if (head == "move") {
      if (n < 3 || !a.at(0).is_list()) return std::nullopt;
      const SNode& obj = a.at(0);
      Args what(a.doc(), obj);
      const std::string_view kind_name = a.doc().head(obj);
      auto x = a.number(1), y = a.number(2);
      if (!x || !y) return std::nullopt;
      if (kind_name == "ball" && what.size() == 0) {
        cmd::MoveBall m{{*x, *y}, std::nullopt};
        if (n == 5) {
          auto vx = a.number(3), vy = a.number(4);
          if (!vx || !vy) return std::nullopt;
          m.vel = rp::Vec2{*vx, *vy};
        } else if (n != 3) {
          return std::nullopt;
        }
        return m;
      }
      if (kind_name == "player" && what.size() == 2 && (what.at(0).is_atom() || what.at(0).is_string())) {
        auto u = what.integer(1);
        if (!u || *u < 1 || *u > 11) return std::nullopt;
        cmd::MovePlayer m{std::string(what.at(0).text), *u, {*x, *y}, std::nullopt, std::nullopt};
        if (n >= 4) {
          auto dir = a.number(3);
          if (!dir) return std::nullopt;
          m.body_deg = dir;
        }
        if (n == 6) {
          auto vx = a.number(4), vy = a.number(5);
          if (!vx || !vy) return std::nullopt;
          m.vel = rp::Vec2{*vx, *vy};
        } else if (n != 3 && n != 4) {
          return std::nullopt;
        }
        return m;
      }
      return std::nullopt;
    }
  }
  unknown = true;
  return std::nullopt;
}

}  // namespace

std::string_view strip_nul(std::string_view datagram, bool& missing_nul) {
  const auto nul = datagram.find('\0');
  missing_nul = nul == std::string_view::npos;
  return missing_nul ? datagram : datagram.substr(0, nul);
}

void CommandParser::parse(ClientKind kind, std::string_view datagram, ParsedCommands& out) {
  out.commands.clear();
  out.replies.clear();
  out.faults = 0;
  const std::string_view text = strip_nul(datagram, out.missing_nul);
  if (out.missing_nul) out.replies.emplace_back("(warning message_not_null_terminated)");
  auto fail = [&](std::string_view reply) {
    out.replies.emplace_back(reply);
    ++out.faults;
  };
  if (auto err = parser_.parse(text, doc_)) {
    // rcssserver refuses the whole datagram when it does not parse.
    fail(kIllegalForm);
    return;
  }
  for (const SNode* node = doc_.first(); node != nullptr; node = doc_.next(*node)) {
    if (!node->is_list() || doc_.first_child(*node) == nullptr || !doc_.first_child(*node)->is_atom()) {
      fail(kIllegalForm);
      continue;
    }
    const std::string_view head = doc_.head(*node);
    const Args args(doc_, *node);
    bool unknown = false;
    Result r = parse_common(head, args, unknown);
    if (!r && unknown) {
      unknown = false;
      r = kind == ClientKind::kPlayer ? parse_player(head, args, unknown) : parse_coach(kind, head, args, unknown);
    }
    if (r)
      out.commands.push_back(std::move(*r));
    else
      fail(unknown ? kUnknown : kIllegalForm);
  }
}

std::optional<InitRequest> CommandParser::parse_init(ClientKind kind, std::string_view datagram) {
  bool missing = false;
  const std::string_view text = strip_nul(datagram, missing);
  if (parser_.parse(text, doc_)) return std::nullopt;
  const SNode* node = doc_.first();
  if (node == nullptr || !node->is_list() || doc_.next(*node) != nullptr) return std::nullopt;
  const std::string_view head = doc_.head(*node);
  if (head != "init" && head != "reconnect") return std::nullopt;
  const Args a(doc_, *node);
  InitRequest req;
  req.reconnect = head == "reconnect";
  std::size_t i = 0;
  if (kind != ClientKind::kTrainer || req.reconnect) {
    if (a.size() == 0 || a.at(0).is_list()) return std::nullopt;
    req.team = std::string(a.at(0).text);
    if (req.team.empty() || req.team.size() > 15) return std::nullopt;
    for (char c : req.team)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return std::nullopt;
    i = 1;
  }
  if (req.reconnect) {
    auto u = a.integer(1);
    if (!u || *u < 1 || *u > 11) return std::nullopt;
    req.unum = *u;
    i = 2;
  }
  for (; i < a.size(); ++i) {
    const SNode& opt = a.at(i);
    if (!opt.is_list()) return std::nullopt;
    const std::string_view name = doc_.head(opt);
    const Args inner(doc_, opt);
    if (name == "version") {
      auto v = inner.number(0);
      if (!v || inner.size() != 1 || *v < 1 || *v > 99) return std::nullopt;
      req.version = static_cast<int>(*v);
    } else if (name == "goalie" && inner.size() == 0) {
      req.goalie = true;
    } else {
      return std::nullopt;
    }
  }
  return req;
}

}  // namespace minisim::server
