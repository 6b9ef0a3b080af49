// Policy files: the JSON form of an evolved keeper network (see policies/FORMAT.md), load with validation and save.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace keepaway {

/// Number of state variables for n keepers and t takers: 4n + 2t - 3.
constexpr int state_size(int keepers, int takers) { return 4 * keepers + 2 * takers - 3; }

/// Unit activation functions a layer may use.
enum class Activation : std::uint8_t { kTanh, kRelu, kSigmoid, kLinear };

/// Name as written in a policy file ("tanh", "relu", "sigmoid", "linear").
std::string_view activation_name(Activation a);
/// Parses an activation name; nullopt when unknown.
std::optional<Activation> parse_activation(std::string_view name);

/// One dense layer: y = act(W x + b), W row-major with `outputs` rows of `inputs` numbers.
struct DenseLayer {
  int inputs = 0;
  int outputs = 0;
  std::vector<double> weights;  ///< outputs x inputs, row r = weights into output unit r
  std::vector<double> biases;   ///< outputs
  bool operator==(const DenseLayer&) const = default;
};

/// The network of one keeper, chosen by its uniform number.
struct KeeperBlock {
  int uniform = 0;                 ///< 1..keepers
  std::vector<DenseLayer> layers;  ///< one per consecutive pair of layer_sizes
  bool operator==(const KeeperBlock&) const = default;
};

/// Optional per-input affine scaling: the network sees (x - offset) * scale.
struct InputScaling {
  std::vector<double> offset;
  std::vector<double> scale;
  bool operator==(const InputScaling&) const = default;
};

/// Where a policy came from (all fields optional).
struct Provenance {
  std::optional<std::uint64_t> trainer_seed;
  std::optional<int> generation;
  std::optional<double> fitness;                         ///< mean episode duration, s
  std::string command;                                   ///< command line that produced the file
  std::string created;                                   ///< ISO 8601 time stamp
  nlohmann::json parameters = nlohmann::json::object();  ///< trainer parameters, verbatim
  bool operator==(const Provenance&) const = default;
};

/// A whole policy file (format_version 1).
struct PolicyFile {
  static constexpr int kFormatVersion = 1;
  int format_version = kFormatVersion;
  int keepers = 3;
  int takers = 2;
  std::vector<int> layer_sizes;               ///< inputs, hidden..., outputs
  Activation activation = Activation::kTanh;  ///< hidden layers
  Activation output_activation = Activation::kLinear;
  std::optional<InputScaling> input_scaling;
  std::vector<KeeperBlock> blocks;  ///< one per keeper, sorted by uniform number after load
  Provenance provenance;
  bool operator==(const PolicyFile&) const = default;

  /// The block of keeper `uniform`; nullptr when absent.
  const KeeperBlock* block_for(int uniform) const;
};

/// A policy file that cannot be used; what() names the file (or source) and the fault.
class PolicyFileError : public std::runtime_error {
 public:
  PolicyFileError(std::string source, std::string fault);
  const std::string& source() const { return source_; }
  const std::string& fault() const { return fault_; }

 private:
  std::string source_;
  std::string fault_;
};

/// A policy of the given shape with every weight and bias zero (blocks 1..keepers); throws std::invalid_argument.
PolicyFile make_zero_policy(int keepers, int takers, const std::vector<int>& hidden_sizes = {});

/// Checks sizes, counts and values; throws PolicyFileError naming `source`.
void validate_policy(const PolicyFile& policy, const std::string& source);

/// Parses and validates policy JSON text; `source` names it in errors.
PolicyFile parse_policy_json(std::string_view text, const std::string& source);
/// Serialises a policy (validated first) as JSON text, doubles with full precision.
std::string policy_to_json(const PolicyFile& policy);

/// Reads, parses and validates a policy file; throws PolicyFileError naming the path and the fault.
PolicyFile load_policy_file(const std::filesystem::path& path);
/// Writes a policy file (atomically via a temporary next to it); throws PolicyFileError on I/O failure.
void save_policy_file(const std::filesystem::path& path, const PolicyFile& policy);

}  // namespace keepaway
