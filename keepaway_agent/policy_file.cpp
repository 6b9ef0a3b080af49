// Policy files: JSON parsing with a named fault for every way a file can be wrong, and exact serialisation.
#include "keepaway_agent/policy_file.hpp"

#include "keepaway_agent/file_text.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace keepaway {

namespace {

using nlohmann::json;

constexpr int kMaxPlayers = 11;
constexpr int kMaxHidden = 4096;

[[noreturn]] void fail(const std::string& source, const std::string& fault) { throw PolicyFileError(source, fault); }

const json& require(const json& obj, const char* key, const std::string& where, const std::string& source) {
  auto it = obj.find(key);
  if (it == obj.end()) fail(source, where + (where.empty() ? "" : ".") + key + ": missing");
  return *it;
}

long long get_int(const json& j, const std::string& where, const std::string& source, long long lo, long long hi) {
  if (!j.is_number_integer()) fail(source, where + ": expected an integer, got " + std::string(j.type_name()));
  const long long v = j.is_number_unsigned() &&
                              j.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<long long>::max())
                          ? std::numeric_limits<long long>::max()
                          : j.get<long long>();
  if (v < lo || v > hi) {
    fail(source, where + ": " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  }
  return v;
}

double get_number(const json& j, const std::string& where, const std::string& source) {
  if (!j.is_number()) fail(source, where + ": expected a number, got " + std::string(j.type_name()));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(source, where + ": not a finite number");
  return v;
}

std::vector<double> get_numbers(const json& j, std::size_t n, const std::string& where, const std::string& source) {
  if (!j.is_array()) fail(source, where + ": expected an array, got " + std::string(j.type_name()));
  if (j.size() != n)
    fail(source, where + ": expected " + std::to_string(n) + " numbers, got " + std::to_string(j.size()));
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(get_number(j[i], where + "[" + std::to_string(i) + "]", source));
  return out;
}

Activation get_activation(const json& j, const std::string& where, const std::string& source) {
  if (!j.is_string()) fail(source, where + ": expected a string, got " + std::string(j.type_name()));
  const auto a = parse_activation(j.get<std::string>());
  if (!a) fail(source, where + ": unknown activation '" + j.get<std::string>() + "' (tanh, relu, sigmoid, linear)");
  return *a;
}

DenseLayer parse_layer(const json& j, int in, int out, const std::string& where, const std::string& source) {
  if (!j.is_object()) fail(source, where + ": expected an object");
  DenseLayer layer;
  layer.inputs = in;
  layer.outputs = out;
  const json& w = require(j, "weights", where, source);
  if (!w.is_array()) fail(source, where + ".weights: expected an array of rows");
  if (w.size() != static_cast<std::size_t>(out)) {
    fail(source, where + ".weights: expected " + std::to_string(out) + " rows, got " + std::to_string(w.size()));
  }
  layer.weights.reserve(static_cast<std::size_t>(in) * static_cast<std::size_t>(out));
  for (int r = 0; r < out; ++r) {
    auto row = get_numbers(w[static_cast<std::size_t>(r)], static_cast<std::size_t>(in),
                           where + ".weights[" + std::to_string(r) + "]", source);
    layer.weights.insert(layer.weights.end(), row.begin(), row.end());
  }
  layer.biases =
      get_numbers(require(j, "biases", where, source), static_cast<std::size_t>(out), where + ".biases", source);
  return layer;
}

json layer_to_json(const DenseLayer& layer) {
  json rows = json::array();
  for (int r = 0; r < layer.outputs; ++r) {
    const auto first = layer.weights.begin() + static_cast<std::ptrdiff_t>(r) * layer.inputs;
    rows.push_back(std::vector<double>(first, first + layer.inputs));
  }
  return json{{"weights", std::move(rows)}, {"biases", layer.biases}};
}

}  // namespace

std::string_view activation_name(Activation a) {
  switch (a) {
    case Activation::kTanh: return "tanh";
    case Activation::kRelu: return "relu";
    case Activation::kSigmoid: return "sigmoid";
    case Activation::kLinear: return "linear";
  }
  return "linear";
}

std::optional<Activation> parse_activation(std::string_view name) {
  if (name == "tanh") return Activation::kTanh;
  if (name == "relu") return Activation::kRelu;
  if (name == "sigmoid") return Activation::kSigmoid;
  if (name == "linear") return Activation::kLinear;
  return std::nullopt;
}

const KeeperBlock* PolicyFile::block_for(int uniform) const {
  for (const auto& b : blocks) {
    if (b.uniform == uniform) return &b;
  }
  return nullptr;
}

PolicyFileError::PolicyFileError(std::string source, std::string fault)
    : std::runtime_error(source + ": " + fault), source_(std::move(source)), fault_(std::move(fault)) {}

PolicyFile make_zero_policy(int keepers, int takers, const std::vector<int>& hidden_sizes) {
  if (keepers < 2 || keepers > kMaxPlayers) throw std::invalid_argument("keepers must be in [2, 11]");
  if (takers < 1 || takers > kMaxPlayers) throw std::invalid_argument("takers must be in [1, 11]");
  PolicyFile p;
  p.keepers = keepers;
  p.takers = takers;
  p.layer_sizes.push_back(state_size(keepers, takers));
  for (int h : hidden_sizes) {
    if (h < 1 || h > kMaxHidden) throw std::invalid_argument("hidden layer sizes must be in [1, 4096]");
    p.layer_sizes.push_back(h);
  }
  p.layer_sizes.push_back(keepers);
  for (int k = 1; k <= keepers; ++k) {
    KeeperBlock b;
    b.uniform = k;
    for (std::size_t l = 0; l + 1 < p.layer_sizes.size(); ++l) {
      DenseLayer layer;
      layer.inputs = p.layer_sizes[l];
      layer.outputs = p.layer_sizes[l + 1];
      layer.weights.assign(static_cast<std::size_t>(layer.inputs) * static_cast<std::size_t>(layer.outputs), 0.0);
      layer.biases.assign(static_cast<std::size_t>(layer.outputs), 0.0);
      b.layers.push_back(std::move(layer));
    }
    p.blocks.push_back(std::move(b));
  }
  return p;
}

void validate_policy(const PolicyFile& p, const std::string& source) {
  if (p.format_version != PolicyFile::kFormatVersion) {
    fail(source, "format_version " + std::to_string(p.format_version) + " is not supported (expected 1)");
  }
  if (p.keepers < 2 || p.keepers > kMaxPlayers)
    fail(source, "keepers: " + std::to_string(p.keepers) + " is out of range [2, 11]");
  if (p.takers < 1 || p.takers > kMaxPlayers)
    fail(source, "takers: " + std::to_string(p.takers) + " is out of range [1, 11]");
  if (p.layer_sizes.size() < 2) fail(source, "layer_sizes: expected at least [inputs, outputs]");
  const int inputs = state_size(p.keepers, p.takers);
  if (p.layer_sizes.front() != inputs) {
    fail(source, "layer_sizes[0]: expected " + std::to_string(inputs) + " inputs (4n+2t-3), got " +
                     std::to_string(p.layer_sizes.front()));
  }
  if (p.layer_sizes.back() != p.keepers) {
    fail(source, "layer_sizes: expected " + std::to_string(p.keepers) + " outputs (one per action), got " +
                     std::to_string(p.layer_sizes.back()));
  }
  for (std::size_t l = 1; l + 1 < p.layer_sizes.size(); ++l) {
    if (p.layer_sizes[l] < 1 || p.layer_sizes[l] > kMaxHidden) {
      fail(source, "layer_sizes[" + std::to_string(l) + "]: " + std::to_string(p.layer_sizes[l]) +
                       " is out of range [1, 4096]");
    }
  }
  if (p.input_scaling) {
    for (const auto* v : {&p.input_scaling->offset, &p.input_scaling->scale}) {
      const char* name = v == &p.input_scaling->offset ? "input_scaling.offset" : "input_scaling.scale";
      if (v->size() != static_cast<std::size_t>(inputs)) {
        fail(source,
             std::string(name) + ": expected " + std::to_string(inputs) + " numbers, got " + std::to_string(v->size()));
      }
      for (double x : *v) {
        if (!std::isfinite(x)) fail(source, std::string(name) + ": not a finite number");
      }
    }
  }
  if (p.blocks.size() != static_cast<std::size_t>(p.keepers)) {
    fail(source, "blocks: expected " + std::to_string(p.keepers) + " blocks (one per keeper), got " +
                     std::to_string(p.blocks.size()));
  }
  std::vector<bool> seen(static_cast<std::size_t>(p.keepers) + 1, false);
  for (std::size_t b = 0; b < p.blocks.size(); ++b) {
    const auto& blk = p.blocks[b];
    const std::string where = "blocks[" + std::to_string(b) + "]";
    if (blk.uniform < 1 || blk.uniform > p.keepers) {
      fail(source, where + ".uniform: " + std::to_string(blk.uniform) + " is out of range [1, " +
                       std::to_string(p.keepers) + "]");
    }
    if (seen[static_cast<std::size_t>(blk.uniform)])
      fail(source, where + ".uniform: " + std::to_string(blk.uniform) + " appears twice");
    seen[static_cast<std::size_t>(blk.uniform)] = true;
    if (blk.layers.size() + 1 != p.layer_sizes.size()) {
      fail(source, where + ".layers: expected " + std::to_string(p.layer_sizes.size() - 1) + " layers, got " +
                       std::to_string(blk.layers.size()));
    }
    for (std::size_t l = 0; l < blk.layers.size(); ++l) {
      const auto& layer = blk.layers[l];
      const std::string lw = where + ".layers[" + std::to_string(l) + "]";
      if (layer.inputs != p.layer_sizes[l] || layer.outputs != p.layer_sizes[l + 1] ||
          layer.weights.size() != static_cast<std::size_t>(layer.inputs) * static_cast<std::size_t>(layer.outputs) ||
          layer.biases.size() != static_cast<std::size_t>(layer.outputs)) {
        fail(source, lw + ": size does not match layer_sizes");
      }
      for (double x : layer.weights) {
        if (!std::isfinite(x)) fail(source, lw + ".weights: not a finite number");
      }
      for (double x : layer.biases) {
        if (!std::isfinite(x)) fail(source, lw + ".biases: not a finite number");
      }
    }
  }
  if (p.provenance.fitness && !std::isfinite(*p.provenance.fitness))
    fail(source, "provenance.fitness: not a finite number");
}

PolicyFile parse_policy_json(std::string_view text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    fail(source, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) fail(source, "expected a JSON object at the top level");
  PolicyFile p;
  const json& fmt = require(doc, "format", "", source);
  if (!fmt.is_string() || fmt.get<std::string>() != "keepaway-policy")
    fail(source, "format: expected \"keepaway-policy\"");
  p.format_version = static_cast<int>(
      get_int(require(doc, "format_version", "", source), "format_version", source, -1000000, 1000000));
  if (p.format_version != PolicyFile::kFormatVersion) {
    fail(source, "format_version " + std::to_string(p.format_version) + " is not supported (expected 1)");
  }
  p.keepers = static_cast<int>(get_int(require(doc, "keepers", "", source), "keepers", source, 2, kMaxPlayers));
  p.takers = static_cast<int>(get_int(require(doc, "takers", "", source), "takers", source, 1, kMaxPlayers));
  const json& sizes = require(doc, "layer_sizes", "", source);
  if (!sizes.is_array()) fail(source, "layer_sizes: expected an array of integers");
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    p.layer_sizes.push_back(
        static_cast<int>(get_int(sizes[i], "layer_sizes[" + std::to_string(i) + "]", source, 0, kMaxHidden)));
  }
  if (auto it = doc.find("activation"); it != doc.end()) p.activation = get_activation(*it, "activation", source);
  if (auto it = doc.find("output_activation"); it != doc.end())
    p.output_activation = get_activation(*it, "output_activation", source);
  // Shape checks before reading blocks, so the block errors can rely on layer_sizes.
  {
    PolicyFile shape = p;
    shape.blocks.clear();
    try {
      validate_policy(shape, source);
    } catch (const PolicyFileError& e) {
      if (e.fault().rfind("blocks:", 0) != 0) throw;
    }
  }
  const std::size_t inputs = static_cast<std::size_t>(p.layer_sizes.front());
  if (auto it = doc.find("input_scaling"); it != doc.end() && !it->is_null()) {
    if (!it->is_object()) fail(source, "input_scaling: expected an object");
    InputScaling s;
    s.offset = get_numbers(require(*it, "offset", "input_scaling", source), inputs, "input_scaling.offset", source);
    s.scale = get_numbers(require(*it, "scale", "input_scaling", source), inputs, "input_scaling.scale", source);
    p.input_scaling = std::move(s);
  }
  const json& blocks = require(doc, "blocks", "", source);
  if (!blocks.is_array()) fail(source, "blocks: expected an array");
  if (blocks.size() != static_cast<std::size_t>(p.keepers)) {
    fail(source, "blocks: expected " + std::to_string(p.keepers) + " blocks (one per keeper), got " +
                     std::to_string(blocks.size()));
  }
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::string where = "blocks[" + std::to_string(b) + "]";
    const json& jb = blocks[b];
    if (!jb.is_object()) fail(source, where + ": expected an object");
    KeeperBlock blk;
    blk.uniform =
        static_cast<int>(get_int(require(jb, "uniform", where, source), where + ".uniform", source, 1, p.keepers));
    const json& layers = require(jb, "layers", where, source);
    if (!layers.is_array()) fail(source, where + ".layers: expected an array");
    if (layers.size() + 1 != p.layer_sizes.size()) {
      fail(source, where + ".layers: expected " + std::to_string(p.layer_sizes.size() - 1) + " layers, got " +
                       std::to_string(layers.size()));
    }
    for (std::size_t l = 0; l < layers.size(); ++l) {
      blk.layers.push_back(parse_layer(layers[l], p.layer_sizes[l], p.layer_sizes[l + 1],
                                       where + ".layers[" + std::to_string(l) + "]", source));
    }
    p.blocks.push_back(std::move(blk));
  }
  if (auto it = doc.find("provenance"); it != doc.end() && !it->is_null()) {
    if (!it->is_object()) fail(source, "provenance: expected an object");
    const json& pv = *it;
    if (auto f = pv.find("trainer_seed"); f != pv.end()) {
      if (!f->is_number_unsigned()) fail(source, "provenance.trainer_seed: expected a non-negative integer");
      p.provenance.trainer_seed = f->get<std::uint64_t>();
    }
    if (auto f = pv.find("generation"); f != pv.end()) {
      p.provenance.generation =
          static_cast<int>(get_int(*f, "provenance.generation", source, 0, std::numeric_limits<int>::max()));
    }
    if (auto f = pv.find("fitness"); f != pv.end()) p.provenance.fitness = get_number(*f, "provenance.fitness", source);
    for (auto [key, member] :
         {std::pair{"command", &p.provenance.command}, std::pair{"created", &p.provenance.created}}) {
      if (auto f = pv.find(key); f != pv.end()) {
        if (!f->is_string()) fail(source, std::string("provenance.") + key + ": expected a string");
        *member = f->get<std::string>();
      }
    }
    if (auto f = pv.find("parameters"); f != pv.end()) {
      if (!f->is_object()) fail(source, "provenance.parameters: expected an object");
      p.provenance.parameters = *f;
    }
  }
  std::sort(p.blocks.begin(), p.blocks.end(),
            [](const KeeperBlock& a, const KeeperBlock& b) { return a.uniform < b.uniform; });
  validate_policy(p, source);
  return p;
}

std::string policy_to_json(const PolicyFile& p) {
  validate_policy(p, "policy");
  json doc = json::object();
  doc["format"] = "keepaway-policy";
  doc["format_version"] = p.format_version;
  doc["keepers"] = p.keepers;
  doc["takers"] = p.takers;
  doc["layer_sizes"] = p.layer_sizes;
  doc["activation"] = std::string(activation_name(p.activation));
  doc["output_activation"] = std::string(activation_name(p.output_activation));
  if (p.input_scaling)
    doc["input_scaling"] = json{{"offset", p.input_scaling->offset}, {"scale", p.input_scaling->scale}};
  json blocks = json::array();
  for (const auto& b : p.blocks) {
    json layers = json::array();
    for (const auto& l : b.layers) layers.push_back(layer_to_json(l));
    blocks.push_back(json{{"uniform", b.uniform}, {"layers", std::move(layers)}});
  }
  doc["blocks"] = std::move(blocks);
  json pv = json::object();
  if (p.provenance.trainer_seed) pv["trainer_seed"] = *p.provenance.trainer_seed;
  if (p.provenance.generation) pv["generation"] = *p.provenance.generation;
  if (p.provenance.fitness) pv["fitness"] = *p.provenance.fitness;
  if (!p.provenance.command.empty()) pv["command"] = p.provenance.command;
  if (!p.provenance.created.empty()) pv["created"] = p.provenance.created;
  if (!p.provenance.parameters.empty()) pv["parameters"] = p.provenance.parameters;
  doc["provenance"] = std::move(pv);
  return doc.dump(1) + "\n";  // nlohmann prints doubles with max_digits10: the round trip is exact
}

PolicyFile load_policy_file(const std::filesystem::path& path) {
  return parse_policy_json(read_file_text(path), path.string());
}

void save_policy_file(const std::filesystem::path& path, const PolicyFile& policy) {
  write_file_atomically(path, policy_to_json(policy));
}

}  // namespace keepaway
