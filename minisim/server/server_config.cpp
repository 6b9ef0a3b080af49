// Command-line parsing for minisim: the parameter tokens through rcss_protocol's tables, our flags by hand.
#include "minisim/server/server_config.hpp"

#include <charconv>
#include <sstream>

#include "minisim/core/param_ranges.hpp"
#include "minisim/core/param_tokens.hpp"

namespace minisim::server {
namespace {

namespace rp = rcss::protocol;

std::uint64_t parse_seed(const std::string& flag, const std::string& value) {
  std::int64_t v = 0;
  auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || ptr != value.data() + value.size() || v < 0)
    throw UsageError(flag + "=" + value + ": expected an integer in [0, 2^63)");
  return static_cast<std::uint64_t>(v);
}

int parse_count(const std::string& flag, const std::string& value) {
  int v = 0;
  auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || ptr != value.data() + value.size() || v < 0)
    throw UsageError(flag + " " + value + ": expected an integer in [0, 2147483647]");
  return v;
}

void check_port(const std::string& name, int port) {
  if (port < 0 || port > 65535)
    throw UsageError("server::" + name + "=" + std::to_string(port) + " is out of range [0, 65535]");
}

}  // namespace

ServerConfig parse_command_line(const std::vector<std::string>& args) {
  ServerConfig c;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string token = args[i];
    // rcssserver also accepts a leading dash: -server::port=6000
    std::string_view body = token;
    while (!body.empty() && body.front() == '-' && body.find("::") != std::string_view::npos &&
           body.find("::") > body.find_first_not_of('-'))
      body.remove_prefix(1);
    auto value_of = [&](const std::string& flag) -> std::string {
      const auto eq = token.find('=');
      if (eq != std::string::npos) return token.substr(eq + 1);
      if (i + 1 >= args.size()) throw UsageError(flag + ": expected a value");
      return args[++i];
    };
    const std::string flag = token.substr(0, token.find('='));
    if (body.rfind("server::random_seed=", 0) == 0 || body.rfind("player::random_seed=", 0) == 0) {
      const std::string v(body.substr(body.find('=') + 1));
      if (v != "-1") c.seed = parse_seed(std::string(body.substr(0, body.find('='))), v);
    } else if (minisim::is_param_token(body)) {
      try {
        minisim::apply_param_token(body, c.server, c.player);
      } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
      }
    } else if (flag == "--help" || flag == "-h") {
      c.help = true;
    } else if (flag == "--max-episodes") {
      c.max_episodes = parse_count(flag, value_of(flag));
    } else if (flag == "--synch-timeout-ms") {
      c.synch_timeout_ms = parse_count(flag, value_of(flag));
      if (c.synch_timeout_ms < 1) throw UsageError("--synch-timeout-ms 0: expected an integer in [1, 2147483647]");
    } else if (flag == "--absent-after") {
      c.absent_after = parse_count(flag, value_of(flag));
      if (c.absent_after < 1) throw UsageError("--absent-after 0: expected an integer in [1, 2147483647]");
    } else if (flag == "--seed") {
      c.seed = parse_seed(flag, value_of(flag));
    } else if (flag == "--bind") {
      c.bind_address = value_of(flag);
    } else if (flag == "--log-level") {
      c.log_level = value_of(flag);
      static const char* kLevels[] = {"trace", "debug", "info", "warn", "error", "critical", "off"};
      bool ok = false;
      for (const char* l : kLevels) ok = ok || c.log_level == l;
      if (!ok)
        throw UsageError("--log-level " + c.log_level +
                         ": expected one of trace, debug, info, warn, error, critical, off");
    } else {
      throw UsageError("unknown argument " + token +
                       " (parameters are server::NAME=VALUE or player::NAME=VALUE; see --help)");
    }
  }
  check_port("port", c.server.port);
  check_port("coach_port", c.server.coach_port);
  check_port("olcoach_port", c.server.olcoach_port);
  try {
    minisim::check_ranges(c.server);
    minisim::check_ranges(c.player);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return c;
}

std::string help_text() {
  std::ostringstream os;
  os << "minisim: a protocol-compatible stand-in for rcssserver 15.0.1 (keepaway).\n\n"
        "Usage: minisim [server::NAME=VALUE ...] [player::NAME=VALUE ...] [options]\n\n"
        "Options:\n"
        "  --max-episodes N   exit cleanly after N keepaway episodes (0: never)\n"
        "  --seed S           random seed (also server::random_seed=S); drawn and logged when absent\n"
        "  --bind ADDR        address to listen on (default 127.0.0.1)\n"
        "  --synch-timeout-ms T  synchronous mode: go on without a client's (done) after T ms (default 1250)\n"
        "  --absent-after N   stop waiting for a client that missed N cycles in a row, until it talks again (default "
        "20)\n"
        "  --log-level L      trace, debug, info, warn, error, critical, off (default info)\n"
        "  --help             this text\n\n"
        "Server parameters (server::NAME=VALUE; default, unit, meaning):\n";
  for (const auto& row : rp::server_param_table()) {
    os << "  " << row.name << " = " << row.default_text;
    if (!row.unit.empty()) os << " [" << row.unit << "]";
    os << "  " << row.help;
    if (auto r = minisim::param_range(row.name)) os << " (range " << r->lo << " .. " << r->hi << ")";
    os << '\n';
  }
  os << "\nPlayer parameters (player::NAME=VALUE):\n";
  for (const auto& row : rp::player_param_table()) {
    os << "  " << row.name << " = " << row.default_text;
    if (!row.unit.empty()) os << " [" << row.unit << "]";
    os << "  " << row.help << '\n';
  }
  return os.str();
}

}  // namespace minisim::server
