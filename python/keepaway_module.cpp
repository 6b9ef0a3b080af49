// _keepaway: the pybind11 core of the Python package keepaway (KeepawayEnv's matches, policy evaluations).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "keepaway_agent/join_gaps.hpp"
#include "keepaway_agent/policy.hpp"
#include "trainer/classic_setup.hpp"
#include "trainer/inprocess/keepaway_env.hpp"
#include "trainer/inprocess/policy_evaluation.hpp"

namespace py = pybind11;
using trainer::inprocess::EnvOptions;
using trainer::inprocess::KeepawayEnv;

namespace {

py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

std::unique_ptr<KeepawayEnv> make_env(int keepers, int takers, double width, double length, int learner,
                                      const std::string& others, double max_episode_seconds,
                                      const std::vector<std::string>& server_args) {
  EnvOptions o;
  o.setup.keepers = keepers;
  o.setup.takers = takers;
  o.setup.region_width_m = width;
  o.setup.region_length_m = length;
  o.setup.server_args = server_args;
  o.learner_unum = learner;
  if (!(width > 0.0) || !(length > 0.0)) throw std::invalid_argument("width and length must be > 0 m");
  if (!(max_episode_seconds > 0.0)) throw std::invalid_argument("max_episode_seconds must be > 0");
  const double cycle_s = trainer::cycle_seconds(trainer::inprocess::classic_server_tokens(o.setup));
  o.max_episode_cycles = std::max(1L, std::lround(max_episode_seconds / cycle_s));
  (void)keepaway::make_policy(others, keepers, takers, 1);  // a bad spec fails here, not in the match thread
  o.other_keepers = [others, keepers, takers](int unum) { return keepaway::make_policy(others, keepers, takers, unum); };
  return std::make_unique<KeepawayEnv>(std::move(o));
}

}  // namespace

PYBIND11_MODULE(_keepaway, m) {
  m.doc() = "C++ core of keepaway: in-process 3v2 (any n vs t) keepaway matches on minisim's server";
  py::class_<KeepawayEnv>(m, "Env")
      .def(py::init(&make_env), py::arg("keepers") = 3, py::arg("takers") = 2, py::arg("width") = 20.0,
           py::arg("length") = 20.0, py::arg("learner") = 1, py::arg("others") = "hand",
           py::arg("max_episode_seconds") = 300.0, py::arg("server_args") = std::vector<std::string>{})
      .def_property_readonly("action_count", &KeepawayEnv::action_count)
      .def_property_readonly("observation_size", &KeepawayEnv::observation_size)
      .def_property_readonly("decision_cycle", &KeepawayEnv::decision_cycle)
      .def(
          "reset",
          [](KeepawayEnv& env, std::uint64_t seed) {
            std::vector<double> obs;
            {
              py::gil_scoped_release free;
              obs = env.reset(seed);
            }
            return to_array(obs);
          },
          py::arg("seed"), "new episode (a new match) from seed; the learner's first observation")
      .def(
          "step",
          [](KeepawayEnv& env, int action) {
            if (env.decision_cycle() < 0) {
              throw std::runtime_error("step() without a pending decision: call reset() (again after an episode ends)");
            }
            trainer::inprocess::StepResult r;
            {
              py::gil_scoped_release free;
              r = env.step(action);
            }
            return py::make_tuple(to_array(r.observation), r.reward, r.terminated, r.truncated);
          },
          py::arg("action"), "(observation, reward_s, terminated, truncated)");

  m.def(
      "evaluate",
      [](const std::string& policy, int episodes, std::uint64_t seed, int jobs, int episodes_per_match, int keepers,
         int takers, const std::string& join_cycles, const std::vector<std::string>& server_args) {
        trainer::inprocess::PolicyEvaluation e;
        e.policy = policy;
        e.episodes = episodes;
        e.seed = seed;
        e.jobs = jobs;
        e.episodes_per_match = episodes_per_match;
        e.keepers = keepers;
        e.takers = takers;
        e.join_cycles = keepaway::parse_join_cycles(join_cycles);
        e.server_args = server_args;
        trainer::inprocess::validate(e);
        std::vector<double> d;
        {
          py::gil_scoped_release free;
          d = trainer::inprocess::evaluate_policy_durations(e);
        }
        return to_array(d);
      },
      py::arg("policy"), py::arg("episodes") = 1000, py::arg("seed") = 1, py::arg("jobs") = 1,
      py::arg("episodes_per_match") = 50, py::arg("keepers") = 3, py::arg("takers") = 2,
      py::arg("join_cycles") = "seeded", py::arg("server_args") = std::vector<std::string>{},
      "episode durations (s) of a keeper policy (hand, random, hold, nn:FILE), as evaluate_policy plays them");
}
