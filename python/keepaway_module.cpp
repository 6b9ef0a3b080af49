// _keepaway: the pybind11 core of the Python package keepaway (KeepawayEnv's matches, policy evaluations).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <span>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "keepaway_agent/join_gaps.hpp"
#include "keepaway_agent/policy.hpp"
#include "keepaway_agent/policy_file.hpp"
#include "trainer/classic_setup.hpp"
#include "trainer/inprocess/keepaway_env.hpp"
#include "trainer/inprocess/match_setup.hpp"
#include "trainer/inprocess/policy_evaluation.hpp"
#include "trainer/inprocess/sarsa_learning.hpp"

namespace py = pybind11;
using trainer::inprocess::EnvOptions;
using trainer::inprocess::KeepawayEnv;

namespace {

py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

EnvOptions env_options(int keepers, int takers, double width, double length, int learner,
                       const std::vector<int>& learners, const std::string& others, double max_episode_seconds,
                       const std::vector<std::string>& server_args) {
  EnvOptions o;
  o.setup.keepers = keepers;
  o.setup.takers = takers;
  o.setup.region_width_m = width;
  o.setup.region_length_m = length;
  o.setup.server_args = server_args;
  o.learner_unum = learner;
  o.learners = learners;
  if (!(width > 0.0) || !(length > 0.0)) throw std::invalid_argument("width and length must be > 0 m");
  if (!(max_episode_seconds > 0.0)) throw std::invalid_argument("max_episode_seconds must be > 0");
  const double cycle_s = trainer::cycle_seconds(trainer::inprocess::classic_server_tokens(o.setup));
  o.max_episode_cycles = std::max(1L, std::lround(max_episode_seconds / cycle_s));
  (void)keepaway::make_policy(others, keepers, takers, 1);  // a bad spec fails here, not in the match thread
  o.other_keepers = [others, keepers, takers](int unum) {
    return keepaway::make_policy(others, keepers, takers, unum);
  };
  return o;
}

std::unique_ptr<KeepawayEnv> make_env(int keepers, int takers, double width, double length, int learner,
                                      const std::vector<int>& learners, const std::string& others,
                                      double max_episode_seconds, const std::vector<std::string>& server_args) {
  return std::make_unique<KeepawayEnv>(
      env_options(keepers, takers, width, length, learner, learners, others, max_episode_seconds, server_args));
}

py::dict rewards_dict(const trainer::inprocess::StepResult& r) {
  py::dict d;
  for (const auto& [u, x] : r.rewards) d[py::int_(u)] = x;
  return d;
}

py::dict frame_dict(const trainer::inprocess::EnvFrame& f) {
  py::array_t<double> players({static_cast<py::ssize_t>(f.players.size()), py::ssize_t{5}});
  auto a = players.mutable_unchecked<2>();
  for (std::size_t i = 0; i < f.players.size(); ++i) {
    const auto& p = f.players[i];
    const auto r = static_cast<py::ssize_t>(i);
    a(r, 0) = p.keeper ? 1.0 : 0.0;
    a(r, 1) = p.unum;
    a(r, 2) = p.x;
    a(r, 3) = p.y;
    a(r, 4) = p.body_deg;
  }
  py::dict d;
  d["cycle"] = f.cycle;
  d["ball"] = py::make_tuple(f.ball_x, f.ball_y);
  d["region"] = py::make_tuple(f.region_length_m, f.region_width_m);
  d["players"] = players;
  return d;
}

/// A keeper policy that asks a Python callable (observation -> action) at every decision, holding the GIL only then.
/// The callable is shared through a shared_ptr, so copies made on worker threads never touch Python's reference
/// counts; the caller keeps the last reference and drops it holding the GIL.
class CallablePolicy final : public keepaway::Policy {
 public:
  CallablePolicy(std::shared_ptr<py::object> fn, int keepers) : fn_(std::move(fn)), keepers_(keepers) {}
  int choose(std::span<const double> features, std::mt19937_64&) override {
    py::gil_scoped_acquire hold;
    long a = 0;
    try {
      py::array_t<double> obs(static_cast<py::ssize_t>(features.size()));
      std::copy(features.begin(), features.end(), obs.mutable_data());
      const py::object r = (*fn_)(obs);
      if (PyBool_Check(r.ptr()) || !PyIndex_Check(r.ptr())) {
        throw std::runtime_error("the policy callable must return an int action, got " + std::string(py::repr(r)));
      }
      a = py::int_(r).cast<long>();
    } catch (py::error_already_set& e) {
      throw std::runtime_error(std::string("the policy callable raised: ") + e.what());
    } catch (const py::cast_error&) {
      throw std::runtime_error("the policy callable must return an int action");  // beyond a long
    }
    if (a < 0 || a >= keepers_) {
      throw std::out_of_range("the policy callable returned action " + std::to_string(a) + " (allowed: 0.." +
                              std::to_string(keepers_ - 1) + ")");
    }
    return static_cast<int>(a);
  }
  std::string name() const override { return "callable"; }

 private:
  std::shared_ptr<py::object> fn_;
  int keepers_;
};

/// n environments stepped together: each env's match runs on its own thread, the GIL released.
class VecEnv {
 public:
  VecEnv(int n, const EnvOptions& options, std::uint64_t seed)
      : seed_(seed), episodes_(static_cast<std::size_t>(n), 0) {
    if (n < 1 || n > 1024) throw std::invalid_argument("n must be in 1..1024, got " + std::to_string(n));
    for (int i = 0; i < n; ++i) envs_.push_back(std::make_unique<KeepawayEnv>(options));
  }
  int size() const { return static_cast<int>(envs_.size()); }
  const KeepawayEnv& env(int i) const { return *envs_.at(static_cast<std::size_t>(i)); }
  /// Seed of env i's k-th episode: a SplitMix64 mix of the vector's seed, i and k.
  std::uint64_t episode_seed(std::size_t i) const {
    return trainer::inprocess::match_stream_seed(seed_, "vec" + std::to_string(i) + "." + std::to_string(episodes_[i]));
  }
  std::vector<std::vector<double>> reset(std::uint64_t seed) {
    seed_ = seed;
    std::fill(episodes_.begin(), episodes_.end(), 0);
    for (std::size_t i = 0; i < envs_.size(); ++i) envs_[i]->reset_async(episode_seed(i));
    std::vector<std::vector<double>> obs;
    for (auto& e : envs_) obs.push_back(e->reset_wait());
    return obs;
  }
  struct Step {
    std::vector<trainer::inprocess::StepResult> results;
    std::vector<std::vector<double>> next_obs;  // the new episode's first observation where one ended
    std::vector<std::uint64_t> seeds;           // the seed of each env's current episode
  };
  Step step(const std::vector<int>& actions) {
    if (actions.size() != envs_.size()) {
      throw std::invalid_argument("step: " + std::to_string(actions.size()) + " actions for " +
                                  std::to_string(envs_.size()) + " envs");
    }
    for (std::size_t i = 0; i < envs_.size(); ++i) {
      if (actions[i] < 0 || actions[i] >= envs_[i]->action_count()) {
        throw std::out_of_range("action " + std::to_string(actions[i]) + " of env " + std::to_string(i) +
                                " is out of range");
      }
    }
    for (std::size_t i = 0; i < envs_.size(); ++i) envs_[i]->step_async(actions[i]);
    Step s;
    for (auto& e : envs_) s.results.push_back(e->step_wait());
    std::vector<bool> ended(envs_.size());
    for (std::size_t i = 0; i < envs_.size(); ++i) {
      ended[i] = s.results[i].terminated || s.results[i].truncated;
      if (ended[i]) {
        ++episodes_[i];
        envs_[i]->reset_async(episode_seed(i));
      }
    }
    for (std::size_t i = 0; i < envs_.size(); ++i) {
      s.next_obs.push_back(ended[i] ? envs_[i]->reset_wait() : s.results[i].observation);
      s.seeds.push_back(episode_seed(i));
    }
    return s;
  }

 private:
  std::vector<std::unique_ptr<KeepawayEnv>> envs_;
  std::uint64_t seed_;
  std::vector<long> episodes_;
};

py::array_t<double> to_matrix(const std::vector<std::vector<double>>& rows, std::size_t cols) {
  py::array_t<double> a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(cols)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < cols; ++j) m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = rows[i].at(j);
  }
  return a;
}

trainer::inprocess::PolicyEvaluation evaluation(const std::string& policy,
                                                trainer::inprocess::KeeperPolicyFactory factory, int episodes,
                                                std::uint64_t seed, int jobs, int episodes_per_match, int keepers,
                                                int takers, const std::string& join_cycles,
                                                const std::vector<std::string>& server_args) {
  trainer::inprocess::PolicyEvaluation e;
  e.policy = policy;
  e.keeper_policy = std::move(factory);
  e.episodes = episodes;
  e.seed = seed;
  e.jobs = jobs;
  e.episodes_per_match = episodes_per_match;
  e.keepers = keepers;
  e.takers = takers;
  e.join_cycles = keepaway::parse_join_cycles(join_cycles);
  e.server_args = server_args;
  trainer::inprocess::validate(e);
  return e;
}

py::array_t<double> run_evaluation(const trainer::inprocess::PolicyEvaluation& e) {
  std::vector<double> d;
  {
    py::gil_scoped_release free;
    d = trainer::inprocess::evaluate_policy_durations(e);
  }
  return to_array(d);
}

}  // namespace

PYBIND11_MODULE(_keepaway, m) {
  m.doc() = "C++ core of keepaway: in-process 3v2 (any n vs t) keepaway matches on minisim's server";
  py::class_<KeepawayEnv>(m, "Env")
      .def(py::init(&make_env), py::arg("keepers") = 3, py::arg("takers") = 2, py::arg("width") = 20.0,
           py::arg("length") = 20.0, py::arg("learner") = 1, py::arg("learners") = std::vector<int>{},
           py::arg("others") = "hand", py::arg("max_episode_seconds") = 300.0,
           py::arg("server_args") = std::vector<std::string>{})
      .def_property_readonly("action_count", &KeepawayEnv::action_count)
      .def_property_readonly("observation_size", &KeepawayEnv::observation_size)
      .def_property_readonly("decision_cycle", &KeepawayEnv::decision_cycle)
      .def_property_readonly("decider", &KeepawayEnv::decider)
      .def_property_readonly("learners", &KeepawayEnv::learners)
      .def(
          "frame", [](const KeepawayEnv& env) { return frame_dict(env.frame()); },
          "ground truth at the last event: cycle, ball (x, y), region (length, width), players rows (keeper, unum, x, "
          "y, body)")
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
            return py::make_tuple(to_array(r.observation), r.reward, r.terminated, r.truncated, r.decider,
                                  rewards_dict(r));
          },
          py::arg("action"), "(observation, reward_s, terminated, truncated, next decider, {keeper: reward_s})");

  py::class_<VecEnv>(m, "VecEnv")
      .def(py::init([](int n, int keepers, int takers, double width, double length, int learner,
                       const std::string& others, double max_episode_seconds,
                       const std::vector<std::string>& server_args, std::uint64_t seed) {
             return std::make_unique<VecEnv>(
                 n, env_options(keepers, takers, width, length, learner, {}, others, max_episode_seconds, server_args),
                 seed);
           }),
           py::arg("n"), py::arg("keepers") = 3, py::arg("takers") = 2, py::arg("width") = 20.0,
           py::arg("length") = 20.0, py::arg("learner") = 1, py::arg("others") = "hand",
           py::arg("max_episode_seconds") = 300.0, py::arg("server_args") = std::vector<std::string>{},
           py::arg("seed") = 0)
      .def_property_readonly("n", &VecEnv::size)
      .def_property_readonly("observation_size", [](const VecEnv& v) { return v.env(0).observation_size(); })
      .def_property_readonly("action_count", [](const VecEnv& v) { return v.env(0).action_count(); })
      .def(
          "reset",
          [](VecEnv& v, std::uint64_t seed) {
            std::vector<std::vector<double>> obs;
            {
              py::gil_scoped_release free;
              obs = v.reset(seed);
            }
            return to_matrix(obs, static_cast<std::size_t>(v.env(0).observation_size()));
          },
          py::arg("seed"))
      .def(
          "step",
          [](VecEnv& v, const py::array_t<long, py::array::c_style | py::array::forcecast>& actions) {
            if (actions.ndim() != 1) throw std::invalid_argument("actions must be a 1-d array");
            std::vector<int> a(actions.data(), actions.data() + actions.size());
            VecEnv::Step s;
            {
              py::gil_scoped_release free;
              s = v.step(a);
            }
            const auto n = static_cast<py::ssize_t>(s.results.size());
            const auto cols = static_cast<std::size_t>(v.env(0).observation_size());
            py::array_t<double> rewards(n);
            py::array_t<bool> terminated(n), truncated(n);
            std::vector<std::vector<double>> final_obs;
            for (py::ssize_t i = 0; i < n; ++i) {
              const auto& r = s.results[static_cast<std::size_t>(i)];
              rewards.mutable_at(i) = r.reward;
              terminated.mutable_at(i) = r.terminated;
              truncated.mutable_at(i) = r.truncated;
              final_obs.push_back(r.observation);
            }
            return py::make_tuple(to_matrix(s.next_obs, cols), rewards, terminated, truncated,
                                  to_matrix(final_obs, cols), s.seeds);
          },
          py::arg("actions"),
          "(observations, rewards, terminated, truncated, final observations, episode seeds); ended envs reset");

  m.def(
      "evaluate",
      [](const std::string& policy, int episodes, std::uint64_t seed, int jobs, int episodes_per_match, int keepers,
         int takers, const std::string& join_cycles, const std::vector<std::string>& server_args) {
        return run_evaluation(evaluation(policy, {}, episodes, seed, jobs, episodes_per_match, keepers, takers,
                                         join_cycles, server_args));
      },
      py::arg("policy"), py::arg("episodes") = 1000, py::arg("seed") = 1, py::arg("jobs") = 1,
      py::arg("episodes_per_match") = 50, py::arg("keepers") = 3, py::arg("takers") = 2,
      py::arg("join_cycles") = "seeded", py::arg("server_args") = std::vector<std::string>{},
      "episode durations (s) of a keeper policy (hand, random, hold, nn:FILE, sarsa:FILE), as evaluate_policy plays "
      "them");

  m.def(
      "evaluate_callable",
      [](py::object fn, int episodes, std::uint64_t seed, int jobs, int episodes_per_match, int keepers, int takers,
         const std::string& join_cycles, const std::vector<std::string>& server_args) {
        if (!PyCallable_Check(fn.ptr())) throw py::type_error("policy must be callable");
        const auto holder = std::make_shared<py::object>(fn);
        auto factory = [holder, keepers](int) {
          return std::unique_ptr<keepaway::Policy>(std::make_unique<CallablePolicy>(holder, keepers));
        };
        // The matches' copies of holder are gone when this returns; e's and holder go then, with the GIL held.
        return run_evaluation(evaluation("callable", factory, episodes, seed, jobs, episodes_per_match, keepers, takers,
                                         join_cycles, server_args));
      },
      py::arg("policy"), py::arg("episodes") = 1000, py::arg("seed") = 1, py::arg("jobs") = 1,
      py::arg("episodes_per_match") = 50, py::arg("keepers") = 3, py::arg("takers") = 2,
      py::arg("join_cycles") = "seeded", py::arg("server_args") = std::vector<std::string>{},
      "episode durations (s) with every keeper asking the callable policy(observation) -> action");

  m.def(
      "learn_sarsa",
      [](const std::string& weights, double hours, std::uint64_t seed, int keepers, int takers,
         const std::vector<std::string>& server_args, int save_every) {
        trainer::inprocess::SarsaLearning l;
        l.weights = weights;
        l.hours = hours;
        l.seed = seed;
        l.keepers = keepers;
        l.takers = takers;
        l.server_args = server_args;
        l.save_every_episodes = save_every;
        trainer::inprocess::validate(l);
        std::vector<trainer::inprocess::LearningEpisode> eps;
        {
          py::gil_scoped_release free;
          eps = trainer::inprocess::learn_sarsa_in_process(l);
        }
        std::vector<double> h, d;
        for (const auto& e : eps) {
          h.push_back(e.hours);
          d.push_back(e.duration_s);
        }
        return py::make_tuple(to_array(h), to_array(d));
      },
      py::arg("weights"), py::arg("hours") = 25.0, py::arg("seed") = 1, py::arg("keepers") = 3, py::arg("takers") = 2,
      py::arg("server_args") = std::vector<std::string>{}, py::arg("save_every") = 1000,
      "(hours, durations_s) of build/bin/learn_sarsa's run: every keeper learns with Sarsa(lambda) into `weights`");

  m.def(
      "policy_json", [](const std::string& path) { return keepaway::policy_to_json(keepaway::load_policy_file(path)); },
      py::arg("path"), "a policy file (policies/FORMAT.md), validated, as JSON text");
  m.def(
      "save_policy_json",
      [](const std::string& path, const std::string& text) {
        keepaway::save_policy_file(path, keepaway::parse_policy_json(text, path));
      },
      py::arg("path"), py::arg("text"), "validates policy JSON text and writes it to path");
}
