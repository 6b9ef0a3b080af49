// Batches and results <-> MessagePack.
#include "trainer/mpi/mpi_wire.hpp"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace trainer::mpi {

using nlohmann::json;

std::vector<std::uint8_t> encode_batch(int evaluator, std::uint64_t id, std::span<const EvalRequest> requests) {
  json list = json::array();
  for (const EvalRequest& r : requests) {
    json one = {{"episodes", r.episodes}, {"seed", r.seed}, {"label", r.label}, {"policy", r.keeper_policy}};
    if (r.genome != nullptr) one["genes"] = r.genome->genes;
    list.push_back(std::move(one));
  }
  return json::to_msgpack(json{{"evaluator", evaluator}, {"id", id}, {"requests", std::move(list)}});
}

Batch decode_batch(const std::vector<std::uint8_t>& bytes) {
  try {
    const json j = json::from_msgpack(bytes);
    Batch b;
    b.evaluator = j.at("evaluator").get<int>();
    b.id = j.at("id").get<std::uint64_t>();
    const json& list = j.at("requests");
    b.genomes.resize(list.size());
    b.requests.resize(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      EvalRequest& r = b.requests[i];
      r.episodes = list[i].at("episodes").get<int>();
      r.seed = list[i].at("seed").get<std::uint64_t>();
      r.label = list[i].at("label").get<std::string>();
      r.keeper_policy = list[i].at("policy").get<std::string>();
      if (list[i].contains("genes")) {
        b.genomes[i].genes = list[i].at("genes").get<std::vector<double>>();
        r.genome = &b.genomes[i];
      }
    }
    return b;
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("malformed batch message: ") + e.what());
  }
}

std::vector<std::uint8_t> encode_result(const BatchResult& r) {
  json durations = json::array();
  for (const EvalResult& e : r.results) durations.push_back(e.durations_s);
  return json::to_msgpack(json{{"id", r.id},
                               {"durations", std::move(durations)},
                               {"error", r.error},
                               {"busy_s", r.busy_s},
                               {"episodes", r.episodes}});
}

BatchResult decode_result(const std::vector<std::uint8_t>& bytes) {
  try {
    const json j = json::from_msgpack(bytes);
    BatchResult r;
    r.id = j.at("id").get<std::uint64_t>();
    for (const json& d : j.at("durations")) r.results.push_back(EvalResult{d.get<std::vector<double>>()});
    r.error = j.at("error").get<std::string>();
    r.busy_s = j.at("busy_s").get<double>();
    r.episodes = j.at("episodes").get<long>();
    return r;
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("malformed result message: ") + e.what());
  }
}

}  // namespace trainer::mpi
