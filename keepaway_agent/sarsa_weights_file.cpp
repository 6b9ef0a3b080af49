// Sarsa weight files: versioned JSON with sparse per-keeper tables; a locked read-merge-write save.
#include "keepaway_agent/sarsa_weights_file.hpp"

#include "keepaway_agent/file_text.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>

namespace keepaway {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& source, const std::string& fault) { throw PolicyFileError(source, fault); }

const json& field(const json& obj, const char* key, const std::string& where, const std::string& source) {
  const auto it = obj.find(key);
  if (it == obj.end()) fail(source, where + (where.empty() ? "" : ".") + key + ": missing");
  return *it;
}

long long integer(const json& j, const std::string& where, const std::string& source, long long lo, long long hi) {
  if (!j.is_number_integer()) fail(source, where + ": expected an integer");
  const long long v = j.get<long long>();
  if (v < lo || v > hi)
    fail(source,
         where + ": " + std::to_string(v) + " is out of range " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

double number(const json& j, const std::string& where, const std::string& source) {
  if (!j.is_number()) fail(source, where + ": expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(source, where + ": not finite");
  return v;
}

// An exclusive flock on a side file, released on destruction.
class FileLock {
 public:
  FileLock(const std::filesystem::path& path, const std::string& source) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0664);
    if (fd_ < 0) fail(source, "cannot open lock file " + path.string() + ": " + std::strerror(errno));
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno != EINTR) {
        ::close(fd_);
        fail(source, "cannot lock " + path.string() + ": " + std::strerror(errno));
      }
    }
  }
  ~FileLock() {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

SarsaWeightsFile classic_sarsa_file(int keepers, int takers) {
  SarsaWeightsFile f;
  f.keepers = keepers;
  f.takers = takers;
  f.layout.widths = classic_tile_widths(keepers, takers);
  f.layout.actions = keepers;
  return f;
}

SarsaTable make_sarsa_table(int uniform, long episodes, long updates, const std::vector<double>& weights) {
  SarsaTable t;
  t.uniform = uniform;
  t.episodes = episodes;
  t.updates = updates;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] != 0.0) {
      t.indices.push_back(static_cast<std::uint32_t>(i));
      t.values.push_back(weights[i]);
    }
  }
  return t;
}

std::vector<double> dense_weights(const SarsaTable& table, std::uint32_t memory) {
  std::vector<double> w(memory, 0.0);
  for (std::size_t k = 0; k < table.indices.size(); ++k) w.at(table.indices[k]) = table.values[k];
  return w;
}

SarsaWeightsFile parse_sarsa_json(std::string_view text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    fail(source, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) fail(source, "expected a JSON object");
  const json& fmt = field(doc, "format", "", source);
  if (!fmt.is_string() || fmt.get<std::string>() != "keepaway-sarsa-weights") {
    fail(source, "format: expected \"keepaway-sarsa-weights\" (is this a policy file? use nn:FILE for those)");
  }
  SarsaWeightsFile f;
  f.format_version =
      static_cast<int>(integer(field(doc, "format_version", "", source), "format_version", source, 0, 1 << 30));
  if (f.format_version != 1)
    fail(source, "format_version " + std::to_string(f.format_version) + " is not supported (expected 1)");
  f.keepers = static_cast<int>(integer(field(doc, "keepers", "", source), "keepers", source, 2, 11));
  f.takers = static_cast<int>(integer(field(doc, "takers", "", source), "takers", source, 1, 11));
  const json& tc = field(doc, "tile_coding", "", source);
  if (!tc.is_object()) fail(source, "tile_coding: expected an object");
  const json& hash = field(tc, "hash", "tile_coding", source);
  if (!hash.is_string() || hash.get<std::string>() != kSarsaHash) {
    fail(source,
         "tile_coding.hash: expected \"" + std::string(kSarsaHash) + "\" (weights hashed otherwise cannot be used)");
  }
  const json& widths = field(tc, "widths", "tile_coding", source);
  const auto vars = static_cast<std::size_t>(state_size(f.keepers, f.takers));
  if (!widths.is_array() || widths.size() != vars) {
    fail(source, "tile_coding.widths: expected " + std::to_string(vars) + " numbers for " + std::to_string(f.keepers) +
                     "v" + std::to_string(f.takers));
  }
  for (std::size_t i = 0; i < vars; ++i) {
    const double w = number(widths[i], "tile_coding.widths[" + std::to_string(i) + "]", source);
    if (w <= 0.0) fail(source, "tile_coding.widths[" + std::to_string(i) + "]: must be positive");
    f.layout.widths.push_back(w);
  }
  f.layout.tilings =
      static_cast<int>(integer(field(tc, "tilings", "tile_coding", source), "tile_coding.tilings", source, 1, 1024));
  f.layout.memory = static_cast<std::uint32_t>(
      integer(field(tc, "memory", "tile_coding", source), "tile_coding.memory", source, 1, 1LL << 28));
  f.layout.actions =
      static_cast<int>(integer(field(tc, "actions", "tile_coding", source), "tile_coding.actions", source, 1, 11));
  if (f.layout.actions != f.keepers)
    fail(source, "tile_coding.actions: expected " + std::to_string(f.keepers) + " (one per keeper)");
  if (const auto p = doc.find("params"); p != doc.end()) {
    if (!p->is_object()) fail(source, "params: expected an object");
    for (auto [key, member] : {std::pair{"alpha", &f.params.alpha}, std::pair{"gamma", &f.params.gamma},
                               std::pair{"lambda", &f.params.lambda}, std::pair{"epsilon", &f.params.epsilon},
                               std::pair{"min_trace", &f.params.min_trace}}) {
      if (const auto v = p->find(key); v != p->end()) *member = number(*v, std::string("params.") + key, source);
    }
  }
  const json& tables = field(doc, "tables", "", source);
  if (!tables.is_array()) fail(source, "tables: expected an array");
  for (std::size_t b = 0; b < tables.size(); ++b) {
    const std::string where = "tables[" + std::to_string(b) + "]";
    const json& jt = tables[b];
    if (!jt.is_object()) fail(source, where + ": expected an object");
    SarsaTable t;
    t.uniform =
        static_cast<int>(integer(field(jt, "uniform", where, source), where + ".uniform", source, 1, f.keepers));
    if (find_table(f, t.uniform))
      fail(source, where + ".uniform: keeper " + std::to_string(t.uniform) + " appears twice");
    t.episodes = static_cast<long>(integer(field(jt, "episodes", where, source), where + ".episodes", source, 0,
                                           std::numeric_limits<long>::max()));
    t.updates = static_cast<long>(
        integer(field(jt, "updates", where, source), where + ".updates", source, 0, std::numeric_limits<long>::max()));
    const json& idx = field(jt, "indices", where, source);
    const json& val = field(jt, "values", where, source);
    if (!idx.is_array() || !val.is_array() || idx.size() != val.size()) {
      fail(source, where + ": indices and values must be arrays of the same length");
    }
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const auto i = static_cast<std::uint32_t>(
          integer(idx[k], where + ".indices[" + std::to_string(k) + "]", source, 0, f.layout.memory - 1LL));
      if (!t.indices.empty() && i <= t.indices.back())
        fail(source, where + ".indices: must be strictly ascending (at " + std::to_string(k) + ")");
      t.indices.push_back(i);
      t.values.push_back(number(val[k], where + ".values[" + std::to_string(k) + "]", source));
    }
    f.tables.push_back(std::move(t));
  }
  std::sort(f.tables.begin(), f.tables.end(),
            [](const SarsaTable& a, const SarsaTable& b) { return a.uniform < b.uniform; });
  try {
    (void)SarsaLearner(f.layout, f.params);
  } catch (const std::invalid_argument& e) {
    fail(source, e.what());
  }
  return f;
}

std::string sarsa_to_json(const SarsaWeightsFile& f) {
  json doc = json::object();
  doc["format"] = "keepaway-sarsa-weights";
  doc["format_version"] = f.format_version;
  doc["keepers"] = f.keepers;
  doc["takers"] = f.takers;
  doc["tile_coding"] = json{{"hash", std::string(kSarsaHash)},
                            {"widths", f.layout.widths},
                            {"tilings", f.layout.tilings},
                            {"memory", f.layout.memory},
                            {"actions", f.layout.actions}};
  doc["params"] = json{{"alpha", f.params.alpha},
                       {"gamma", f.params.gamma},
                       {"lambda", f.params.lambda},
                       {"epsilon", f.params.epsilon},
                       {"min_trace", f.params.min_trace}};
  json tables = json::array();
  for (const auto& t : f.tables) {
    tables.push_back(json{{"uniform", t.uniform},
                          {"episodes", t.episodes},
                          {"updates", t.updates},
                          {"indices", t.indices},
                          {"values", t.values}});
  }
  doc["tables"] = std::move(tables);
  return doc.dump() + "\n";  // doubles with max_digits10: the round trip is exact
}

SarsaWeightsFile load_sarsa_file(const std::filesystem::path& path) {
  return parse_sarsa_json(read_file_text(path), path.string());
}

const SarsaTable* find_table(const SarsaWeightsFile& file, int uniform) {
  for (const auto& t : file.tables) {
    if (t.uniform == uniform) return &t;
  }
  return nullptr;
}

void save_sarsa_table(const std::filesystem::path& path, const SarsaWeightsFile& header, const SarsaTable& table) {
  const std::string source = path.string();
  std::filesystem::path lock_path = path;
  lock_path += ".lock";
  FileLock lock(lock_path, source);
  SarsaWeightsFile file = header;
  file.tables.clear();
  if (std::filesystem::exists(path)) {
    file = load_sarsa_file(path);
    if (file.keepers != header.keepers || file.takers != header.takers || !(file.layout == header.layout)) {
      fail(source, "holds weights of another layout (" + std::to_string(file.keepers) + "v" +
                       std::to_string(file.takers) + "); not overwritten");
    }
  }
  std::erase_if(file.tables, [&](const SarsaTable& t) { return t.uniform == table.uniform; });
  file.tables.push_back(table);
  std::sort(file.tables.begin(), file.tables.end(),
            [](const SarsaTable& a, const SarsaTable& b) { return a.uniform < b.uniform; });
  write_file_atomically(path, sarsa_to_json(file));
}

}  // namespace keepaway
