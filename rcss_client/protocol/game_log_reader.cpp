// GameLogReader: rcssserver's version-5 text game log, line by line, into GameLog records; errors name the line.
// Sample: (show 1 ((b) -6 -6 0 0) ((l 1) 0 0x1 9.1294 7.2886 0 0 -1.5 0 (v h 360) (s 8000 1 1 130600) (c 0 0 1 ...)))
#include "rcss_client/protocol/game_log_reader.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <variant>

#include "rcss_client/protocol/decoder.hpp"
#include "rcss_client/protocol/sexpr.hpp"

namespace rcss::protocol {
namespace {

/// The printable start of a line (40 bytes from `offset`), non-printables escaped.
std::string snippet_of(std::string_view line, std::size_t offset = 0) {
  constexpr std::size_t kLength = 40;
  if (offset > line.size()) offset = line.size();
  const std::size_t begin = offset > 10 ? offset - 10 : 0;
  std::string out;
  for (std::size_t i = begin; i < line.size() && i < begin + kLength; ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  return out;
}

/// Walks the children of one list, with typed getters that record the first fault.
class Fields {
 public:
  Fields(const SDocument& doc, const SNode& list) : doc_(doc), node_(doc.first_child(list)) {}
  const SNode* peek() const { return node_; }
  const SNode* take() {
    const SNode* n = node_;
    if (n) node_ = doc_.next(*n);
    return n;
  }
  bool at_end() const { return node_ == nullptr; }
  bool at_atom() const { return node_ && node_->is_atom(); }

 private:
  const SDocument& doc_;
  const SNode* node_;
};

struct Fault {
  std::size_t offset = 0;
  std::string detail;
};

std::optional<int> int_of(const SNode* n) {
  if (!n) return std::nullopt;
  const auto v = to_int(*n);
  return v ? std::optional<int>(static_cast<int>(*v)) : std::nullopt;
}

/// rcssserver writes the state with std::showbase: "0x1f", or "0" for zero.
std::optional<std::uint32_t> state_of(const SNode* n) {
  if (!n || !n->is_atom()) return std::nullopt;
  std::string_view t = n->text;
  int base = 10;
  if (t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) {
    t.remove_prefix(2);
    base = 16;
  }
  std::uint32_t v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v, base);
  if (ec != std::errc() || ptr != t.data() + t.size()) return std::nullopt;
  return v;
}

std::optional<Side> side_of(std::string_view t) {
  if (t == "l") return Side::kLeft;
  if (t == "r") return Side::kRight;
  return std::nullopt;
}

class ShowParser {
 public:
  explicit ShowParser(const SDocument& doc) : doc_(doc) {}

  std::optional<Fault> parse(const SNode& show, GameLogShow& out) {
    Fields f(doc_, show);
    f.take();  // "show"
    const auto time = int_of(f.peek());
    if (!time) return fault(f.peek(), show, "expected the time after 'show'");
    out.time = *time;
    f.take();
    bool ball = false;
    while (const SNode* e = f.take()) {
      if (!e->is_list() || e->child_count == 0) return fault(e, show, "expected a list in a show");
      const SNode& head = *doc_.first_child(*e);
      if (head.is_atom()) {
        if (head.text == "pm") {
          const auto pm = int_of(doc_.next(head));
          if (!pm) return fault(e, show, "expected (pm N)");
          out.play_mode_id = *pm;
        }
        continue;  // (tm ...) and anything newer: not needed
      }
      if (!head.is_list()) return fault(e, show, "expected an object name");
      const std::string_view name = doc_.head(head);
      if (name == "b") {
        if (auto err = parse_ball(*e, out)) return err;
        ball = true;
      } else if (name == "l" || name == "r") {
        GameLogPlayer p;
        if (auto err = parse_player(*e, p)) return err;
        out.players.push_back(std::move(p));
      } else {
        return fault(e, show, "unknown object in a show");
      }
    }
    if (!ball) return fault(nullptr, show, "show without a ball");
    return std::nullopt;
  }

 private:
  std::optional<Fault> fault(const SNode* at, const SNode& fallback, std::string detail) const {
    return Fault{(at ? at : &fallback)->offset, std::move(detail)};
  }

  /// Reads `n` numbers from `f` into `v`.
  bool numbers(Fields& f, double* v, int n) {
    for (int i = 0; i < n; ++i) {
      const SNode* a = f.peek();
      if (!a || !a->is_atom()) return false;
      const auto d = to_double(*a);
      if (!d) return false;
      v[i] = *d;
      f.take();
    }
    return true;
  }

  std::optional<Fault> parse_ball(const SNode& e, GameLogShow& out) {
    Fields f(doc_, e);
    f.take();
    double v[4];
    if (!numbers(f, v, 4) || !f.at_end()) return fault(f.peek(), e, "expected ((b) x y vx vy)");
    out.ball_pos = {v[0], v[1]};
    out.ball_vel = {v[2], v[3]};
    return std::nullopt;
  }

  std::optional<Fault> parse_player(const SNode& e, GameLogPlayer& p) {
    Fields f(doc_, e);
    const SNode* id = f.take();
    Fields idf(doc_, *id);
    const auto side = side_of(idf.take()->text);
    const auto unum = int_of(idf.take());
    if (!side || !unum || *unum < 1 || *unum > 11 || !idf.at_end())
      return fault(id, e, "expected (l|r UNUM) with UNUM 1-11");
    p.side = *side;
    p.unum = *unum;
    const auto type = int_of(f.peek());
    if (!type) return fault(f.peek(), e, "expected the player type");
    p.type = *type;
    f.take();
    const auto state = state_of(f.peek());
    if (!state) return fault(f.peek(), e, "expected the state bits (0x1, 0, ...)");
    p.state = *state;
    f.take();
    double v[6];
    if (!numbers(f, v, 6)) return fault(f.peek(), e, "expected x y vx vy body neck after the state");
    p.pos = {v[0], v[1]};
    p.vel = {v[2], v[3]};
    p.body_deg = v[4];
    p.neck_deg = v[5];
    if (f.at_atom()) {
      double arm[2];
      if (!numbers(f, arm, 2)) return fault(f.peek(), e, "expected the arm's target x y");
      p.arm_target = Vec2{arm[0], arm[1]};
    }
    while (const SNode* s = f.take()) {
      if (!s->is_list()) return fault(s, e, "expected (v ...), (s ...), (f ...) or (c ...)");
      const std::string_view h = doc_.head(*s);
      Fields g(doc_, *s);
      g.take();
      if (h == "v") {
        const SNode* q = g.take();
        double w = 0.0;
        if (!q || !q->is_atom() || (q->text != "h" && q->text != "l") || !numbers(g, &w, 1) || !g.at_end())
          return fault(s, e, "expected (v h|l WIDTH)");
        p.view_high = q->text == "h";
        p.view_width_deg = w;
      } else if (h == "s") {
        double st[4];
        const bool three = numbers(g, st, 3);
        if (!three) return fault(s, e, "expected (s STAMINA EFFORT RECOVERY [CAPACITY])");
        p.stamina = st[0];
        p.effort = st[1];
        p.recovery = st[2];
        if (!g.at_end()) {
          if (!numbers(g, &st[3], 1) || !g.at_end())
            return fault(s, e, "expected (s STAMINA EFFORT RECOVERY [CAPACITY])");
          p.stamina_capacity = st[3];
        }
      } else if (h == "f") {
        const SNode* fs = g.take();
        const auto fside = fs ? side_of(fs->text) : std::nullopt;
        const auto fu = int_of(g.take());
        if (!fside || !fu || !g.at_end()) return fault(s, e, "expected (f SIDE UNUM)");
        p.focus = std::make_pair(*fside, *fu);
      } else if (h == "c") {
        p.counts.clear();
        while (const SNode* c = g.take()) {
          const auto n = int_of(c);
          if (!n) return fault(c, e, "expected integer counts in (c ...)");
          p.counts.push_back(*n);
        }
      }  // newer blocks are skipped
    }
    return std::nullopt;
  }

  const SDocument& doc_;
};

}  // namespace

const GameLogPlayer* GameLogShow::player(Side side, int unum) const {
  for (const auto& p : players)
    if (p.side == side && p.unum == unum) return &p;
  return nullptr;
}

const GameLogShow* GameLog::show_at(int time) const {
  const auto it = by_time_.find(time);
  return it == by_time_.end() ? nullptr : &shows[it->second];
}

std::string GameLogError::to_string() const {
  std::string out = line == 0 ? std::string() : "line " + std::to_string(line) + ": ";
  out += detail;
  if (!snippet.empty()) out += " near '" + snippet + "'";
  return out;
}

void GameLogReader::start(GameLog& out) {
  out = GameLog{};
  header_seen_ = false;
}

std::optional<GameLogError> GameLogReader::read_line(std::string_view line, std::size_t number, GameLog& out) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.find_first_not_of(" \t") == std::string_view::npos) return std::nullopt;
  auto error = [&](std::size_t offset, std::string detail) {
    return GameLogError{number, snippet_of(line, offset), std::move(detail)};
  };
  if (!header_seen_) {
    if (line.size() == 4 && line.substr(0, 3) == "ULG" && (line[3] == '4' || line[3] == '5')) {
      header_seen_ = true;
      out.version = line[3] - '0';
      return std::nullopt;
    }
    return error(0, "expected the header ULG5 (a version-5 text game log)");
  }
  SParser parser;
  SDocument doc;
  if (auto err = parser.parse(line, doc))
    return error(err->offset, std::string(error_kind_name(err->kind)) + ": " + err->detail);
  const SNode* top = doc.first();
  if (!top || !top->is_list() || doc.next(*top)) return error(0, "expected one parenthesised expression per line");
  const std::string_view head = doc.head(*top);
  if (head == "show") {
    GameLogShow show;
    show.line = number;
    ShowParser sp(doc);
    if (auto f = sp.parse(*top, show)) return error(f->offset, f->detail);
    out.by_time_[show.time] = out.shows.size();
    out.shows.push_back(std::move(show));
    return std::nullopt;
  }
  if (head == "playmode") {
    const SNode* t = doc.child(*top, 1);
    const SNode* m = doc.child(*top, 2);
    const auto time = int_of(t);
    if (!time || !m || !m->is_atom() || top->child_count != 3) return error(0, "expected (playmode TIME MODE)");
    out.play_modes.push_back({*time, std::string(m->text)});
    return std::nullopt;
  }
  if (head == "team") {
    const auto time = int_of(doc.child(*top, 1));
    const SNode* l = doc.child(*top, 2);
    const SNode* r = doc.child(*top, 3);
    const auto sl = int_of(doc.child(*top, 4));
    const auto sr = int_of(doc.child(*top, 5));
    if (!time || !l || !r || !l->is_atom() || !r->is_atom() || !sl || !sr)
      return error(0, "expected (team TIME LEFT RIGHT SCORE_L SCORE_R)");
    out.teams.push_back({*time, std::string(l->text), std::string(r->text), *sl, *sr});
    return std::nullopt;
  }
  if (head == "msg") {
    const auto time = int_of(doc.child(*top, 1));
    const auto board = int_of(doc.child(*top, 2));
    const SNode* text = doc.child(*top, 3);
    if (!time || !board || !text || text->is_list()) return error(0, "expected (msg TIME BOARD \"TEXT\")");
    out.msgs.push_back({*time, *board, std::string(text->text)});
    return std::nullopt;
  }
  if (head == "server_param" || head == "player_param" || head == "player_type") {
    MessageDecoder decoder;
    Message msg;
    if (auto err = decoder.decode(line, msg)) return error(err->offset, err->to_string());
    if (auto* sp = std::get_if<ServerParamMsg>(&msg))
      out.server_params = sp->params;
    else if (auto* pp = std::get_if<PlayerParamMsg>(&msg))
      out.player_params = pp->params;
    else if (auto* pt = std::get_if<PlayerTypeMsg>(&msg))
      out.player_types.push_back(pt->type);
    return std::nullopt;
  }
  if (head.empty()) return error(0, "expected a line that starts with a name, as (show ...)");
  ++out.ignored_lines;
  return std::nullopt;
}

std::optional<GameLogError> GameLogReader::read(std::string_view text, GameLog& out) {
  start(out);
  std::size_t number = 0;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    const std::string_view line = text.substr(0, nl);
    ++number;
    if (auto err = read_line(line, number, out)) return err;
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  if (!header_seen_) return GameLogError{0, "", "empty file: expected the header ULG5"};
  return std::nullopt;
}

std::optional<GameLogError> GameLogReader::read(std::istream& in, GameLog& out) {
  start(out);
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (auto err = read_line(line, number, out)) return err;
  }
  if (in.bad()) return GameLogError{number, "", "read error after this line"};
  if (!header_seen_) return GameLogError{0, "", "empty file: expected the header ULG5"};
  return std::nullopt;
}

std::optional<GameLogError> GameLogReader::read_file(const std::string& path, GameLog& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    start(out);
    return GameLogError{0, "", "cannot open game log '" + path + "'"};
  }
  return read(in, out);
}

}  // namespace rcss::protocol
