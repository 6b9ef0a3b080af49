// MpiEvaluator: self-scheduling over ranks; each rank holds at most --jobs batches, so long and short matches balance.
#include "trainer/mpi/mpi_evaluator.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "trainer/mpi/mpi_wire.hpp"

namespace trainer::mpi {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

MpiEvaluator::MpiEvaluator(MpiSession* session, MpiEvaluatorOptions options, const nlohmann::json& worker_config,
                           std::shared_ptr<Evaluator> local, std::shared_ptr<spdlog::logger> logger)
    : session_(session), options_(options), local_(std::move(local)), log_(std::move(logger)) {
  if (options_.jobs < 1 || options_.jobs > 256) throw std::invalid_argument("--jobs out of range (1..256)");
  if (options_.batch_requests < 1) throw std::invalid_argument("--mpi-batch must be >= 1");
  if (!(options_.timeout_s > 0)) throw std::invalid_argument("--mpi-timeout must be > 0");
  if (!local_) throw std::invalid_argument("MpiEvaluator needs a local evaluator");
  pool_ = std::make_unique<BatchPool>(options_.jobs);
  shares_.push_back(RankShare{0, session_ ? session_->host() : std::string("local"), 0, 0, 0.0});
  // mpirun binds each rank to one core unless told otherwise: --jobs threads would then share it.
  const auto check_cores = [&](int rank, int cores) {
    if (log_ && cores > 0 && cores < options_.jobs) {
      log_->warn(
          "mpi: rank {} may run on {} core(s) but has {} threads (--jobs): they share them. Start with mpirun "
          "--bind-to none (or --map-by slot:PE={}), or srun --cpus-per-task={}",
          rank, cores, options_.jobs, options_.jobs, options_.jobs);
    }
  };
  if (session_ != nullptr) check_cores(0, usable_cores());
  if (session_ != nullptr && session_->size() > 1) {
    for (const RankInfo& w : session_->workers()) {
      shares_.push_back(RankShare{w.rank, w.host, 0, 0, 0.0});
      if (log_) log_->info("mpi: rank {} on {} (pid {}), {} threads", w.rank, w.host, w.pid, options_.jobs);
      check_cores(w.rank, w.cores);
    }
    id_ = session_->next_evaluator_id();
    const auto bytes = nlohmann::json::to_msgpack(
        nlohmann::json{{"evaluator", id_}, {"jobs", options_.jobs}, {"config", worker_config}});
    for (int r = 1; r < session_->size(); ++r) session_->post(r, kConfigure, bytes);
  }
  if (log_)
    log_->info("mpi: {} ranks x {} threads, {} request(s) per batch", shares_.size(), options_.jobs,
               options_.batch_requests);
  last_share_log_ = Clock::now();
}

MpiEvaluator::~MpiEvaluator() { log_shares_(true); }

void MpiEvaluator::log_shares_(bool force) {
  if (!log_ || (!force && seconds(Clock::now() - last_share_log_) < options_.share_log_s)) return;
  last_share_log_ = Clock::now();
  long total = 0;
  for (const RankShare& s : shares_) total += s.episodes;
  if (total == 0) return;
  std::string line;
  for (const RankShare& s : shares_) {
    line +=
        fmt::format("{}rank {} ({}): {} batches, {} episodes ({:.1f} %), {:.0f} thread-s", line.empty() ? "" : "; ",
                    s.rank, s.host, s.batches, s.episodes, 100.0 * static_cast<double>(s.episodes) / total, s.busy_s);
  }
  log_->info("mpi shares: {}", line);
}

std::vector<EvalResult> MpiEvaluator::evaluate(std::span<const EvalRequest> requests) {
  const std::size_t per = static_cast<std::size_t>(options_.batch_requests);
  const std::size_t batches = (requests.size() + per - 1) / per;
  const int ranks = static_cast<int>(shares_.size());
  std::vector<EvalResult> results(requests.size());
  std::vector<Clock::time_point> heard(static_cast<std::size_t>(ranks), Clock::now());
  std::vector<std::vector<std::uint64_t>> held(static_cast<std::size_t>(ranks));  // batch ids in each rank's hands
  std::size_t next = 0, finished = 0;
  Clock::duration dispatch{};

  // Batch ids carry this call's number, so an answer left over from a call that failed is recognised and dropped.
  const std::uint64_t call = ++calls_;
  const auto index_of = [&](std::uint64_t id) { return static_cast<std::size_t>(id & 0xffffffffu); };
  const auto span_of = [&](std::uint64_t id) {
    const std::size_t begin = index_of(id) * per;
    return requests.subspan(begin, std::min(per, requests.size() - begin));
  };
  const auto accept = [&](int rank, const BatchResult& r) {
    if ((r.id >> 32) != call) return;  // from an earlier call that failed
    if (index_of(r.id) >= batches)
      throw std::runtime_error("rank " + std::to_string(rank) + " answered an unknown batch");
    auto& ids = held[static_cast<std::size_t>(rank)];
    const auto it = std::find(ids.begin(), ids.end(), r.id);
    if (it == ids.end())
      throw std::runtime_error("rank " + std::to_string(rank) + " answered a batch it was not given");
    ids.erase(it);
    heard[static_cast<std::size_t>(rank)] = Clock::now();
    if (!r.error.empty()) throw EvaluationError("rank " + std::to_string(rank) + ": " + r.error);
    const auto part = span_of(r.id);
    if (r.results.size() != part.size())
      throw std::runtime_error("rank " + std::to_string(rank) + " answered with the wrong number of results");
    const std::size_t begin = index_of(r.id) * per;
    for (std::size_t i = 0; i < part.size(); ++i) results[begin + i] = r.results[i];
    RankShare& s = shares_[static_cast<std::size_t>(rank)];
    ++s.batches;
    s.episodes += r.episodes;
    s.busy_s += r.busy_s;
    ++finished;
  };

  while (finished < batches) {
    const auto t0 = Clock::now();
    // Hand out: rank 0's threads and every worker hold at most `jobs` batches each.
    for (int rank = 0; rank < ranks && next < batches; ++rank) {
      auto& ids = held[static_cast<std::size_t>(rank)];
      while (ids.size() < static_cast<std::size_t>(options_.jobs) && next < batches) {
        const std::uint64_t id = (call << 32) | next++;
        if (ids.empty()) heard[static_cast<std::size_t>(rank)] = Clock::now();
        ids.push_back(id);
        if (rank == 0) {
          Batch b;
          b.id = id;
          const auto part = span_of(id);
          b.requests.assign(part.begin(), part.end());
          pool_->submit(std::move(b), local_);
        } else {
          session_->post(rank, kBatch, encode_batch(id_, id, span_of(id)));
        }
      }
    }
    // Gather the workers' answers.
    bool any = false;
    if (ranks > 1) {
      session_->progress();
      while (auto m = session_->poll(-1)) {
        if (m->tag != kResult) {
          throw std::runtime_error("rank " + std::to_string(m->source) + " sent an unexpected message (tag " +
                                   std::to_string(m->tag) + ")");
        }
        accept(m->source, decode_result(m->bytes));
        any = true;
      }
    }
    dispatch += Clock::now() - t0;
    // Rank 0's own threads; alone it just waits for them, otherwise it comes back soon to look for messages.
    const auto wait = ranks == 1 ? std::chrono::microseconds(50000) : std::chrono::microseconds(any ? 0 : 200);
    for (const BatchResult& r : pool_->take_done(wait)) accept(0, r);
    // A worker with work in hand that stays silent is stuck (or its node is): stop the whole job, naming it.
    for (int rank = 1; rank < ranks; ++rank) {
      const auto i = static_cast<std::size_t>(rank);
      if (!held[i].empty() && seconds(Clock::now() - heard[i]) > options_.timeout_s) {
        const RankInfo& w = session_->workers()[i - 1];
        const std::string what = fmt::format(
            "mpi: rank {} on {} (pid {}) has not answered for {:.0f} s with {} batch(es) in hand (--mpi-timeout); "
            "stopping every rank. The run's last finished generation is checkpointed: continue with --resume.",
            rank, w.host, w.pid, options_.timeout_s, held[i].size());
        if (log_) {
          log_->error("{}", what);
          log_->flush();
        }
        session_->abort(1);
      }
    }
  }
  last_dispatch_s_per_batch_ = batches > 0 ? seconds(dispatch) / static_cast<double>(batches) : 0.0;
  log_shares_(false);
  return results;
}

}  // namespace trainer::mpi
