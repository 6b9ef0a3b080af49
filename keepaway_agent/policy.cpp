// Keeper decision policies: the three benchmark policies and the Eigen forward pass of evolved networks.
#include "keepaway_agent/policy.hpp"

#include "keepaway_agent/sarsa_policy.hpp"

#include <cmath>
#include <stdexcept>

namespace keepaway {

RandomPolicy::RandomPolicy(int keepers) : keepers_(keepers) {
  if (keepers < 1) throw std::invalid_argument("random policy needs at least one action");
}

int RandomPolicy::choose(std::span<const double>, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> pick(0, keepers_ - 1);
  return pick(rng);
}

HandCodedPolicy::HandCodedPolicy(int keepers, int takers) : layout_{keepers, takers} {}

int HandCodedPolicy::choose(std::span<const double> f, std::mt19937_64&) {
  if (f.size() != static_cast<std::size_t>(layout_.size()))
    throw std::invalid_argument("hand-coded policy: wrong state size");
  // T1 is the closest taker to K1.
  if (f[static_cast<std::size_t>(layout_.d_k1_t(1))] >= kHoldRadius_m) return 0;
  int best = 0;
  double best_score = kHoldScore;
  for (int i = 2; i <= layout_.keepers; ++i) {
    const double score = kDistWeight_per_m * f[static_cast<std::size_t>(layout_.min_dist_k_t(i))] +
                         f[static_cast<std::size_t>(layout_.min_ang_k_t(i))];
    if (score > best_score) {
      best_score = score;
      best = i - 1;
    }
  }
  return best;
}

namespace {

void apply(Activation a, Eigen::VectorXd& v) {
  switch (a) {
    case Activation::kTanh: v = v.array().tanh(); break;
    case Activation::kRelu: v = v.array().max(0.0); break;
    case Activation::kSigmoid: v = (1.0 + (-v.array()).exp()).inverse(); break;
    case Activation::kLinear: break;
  }
}

}  // namespace

NeuralPolicy::NeuralPolicy(const PolicyFile& file, int uniform, std::string name)
    : hidden_(file.activation), output_(file.output_activation), name_(std::move(name)) {
  const KeeperBlock* block = file.block_for(uniform);
  if (block == nullptr) {
    throw std::invalid_argument("policy " + name_ + " has no weight block for keeper " + std::to_string(uniform));
  }
  for (const auto& l : block->layers) {
    Layer layer;
    layer.w = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        l.weights.data(), l.outputs, l.inputs);
    layer.b = Eigen::Map<const Eigen::VectorXd>(l.biases.data(), l.outputs);
    buf_.emplace_back(l.outputs);
    layers_.push_back(std::move(layer));
  }
  if (layers_.empty()) throw std::invalid_argument("policy " + name_ + " has no layers");
  if (file.input_scaling) {
    scaled_ = true;
    offset_ = Eigen::Map<const Eigen::VectorXd>(file.input_scaling->offset.data(),
                                                static_cast<Eigen::Index>(file.input_scaling->offset.size()));
    scale_ = Eigen::Map<const Eigen::VectorXd>(file.input_scaling->scale.data(),
                                               static_cast<Eigen::Index>(file.input_scaling->scale.size()));
  }
  buf_.emplace(buf_.begin(), layers_.front().w.cols());
}

const Eigen::VectorXd& NeuralPolicy::forward(std::span<const double> features) {
  if (static_cast<Eigen::Index>(features.size()) != buf_[0].size()) {
    throw std::invalid_argument("policy " + name_ + ": expected " + std::to_string(buf_[0].size()) + " inputs, got " +
                                std::to_string(features.size()));
  }
  buf_[0] = Eigen::Map<const Eigen::VectorXd>(features.data(), static_cast<Eigen::Index>(features.size()));
  if (scaled_) buf_[0] = ((buf_[0] - offset_).array() * scale_.array()).matrix();
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    buf_[l + 1].noalias() = layers_[l].w * buf_[l];
    buf_[l + 1] += layers_[l].b;
    apply(l + 1 == layers_.size() ? output_ : hidden_, buf_[l + 1]);
  }
  return buf_.back();
}

int NeuralPolicy::choose(std::span<const double> features, std::mt19937_64&) {
  const Eigen::VectorXd& out = forward(features);
  int best = 0;
  for (Eigen::Index i = 1; i < out.size(); ++i) {
    if (out[i] > out[best]) best = static_cast<int>(i);  // ties to the lowest index (hold first)
  }
  return best;
}

std::unique_ptr<Policy> make_policy(std::string_view spec, int keepers, int takers, int uniform,
                                    const PolicyOptions& options) {
  if (spec.starts_with("sarsa:") && spec.size() > 6) {
    return std::make_unique<SarsaPolicy>(std::string(spec.substr(6)), keepers, takers, uniform, options);
  }
  if (options.learn)
    throw std::invalid_argument("--learn: policy '" + std::string(spec) + "' does not learn (only sarsa:FILE does)");
  if (spec == "hold") return std::make_unique<HoldPolicy>();
  if (spec == "random") return std::make_unique<RandomPolicy>(keepers);
  if (spec == "hand") return std::make_unique<HandCodedPolicy>(keepers, takers);
  if (spec.starts_with("nn:") && spec.size() > 3) {
    const std::string path(spec.substr(3));
    const PolicyFile file = load_policy_file(path);
    if (file.keepers != keepers || file.takers != takers) {
      throw PolicyFileError(path, "is a " + std::to_string(file.keepers) + "v" + std::to_string(file.takers) +
                                      " policy, the match is " + std::to_string(keepers) + "v" +
                                      std::to_string(takers));
    }
    return std::make_unique<NeuralPolicy>(file, uniform, std::string(spec));
  }
  throw std::invalid_argument("--policy: unknown policy '" + std::string(spec) +
                              "' (hand, random, hold, nn:FILE, sarsa:FILE)");
}

}  // namespace keepaway
