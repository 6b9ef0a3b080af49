// A worker rank's loop: MPI on this thread only, matches on the BatchPool's threads.
#include "trainer/mpi/mpi_worker.hpp"

#include <unistd.h>

#include <map>

#include "trainer/mpi/batch_pool.hpp"
#include "trainer/mpi/mpi_wire.hpp"

namespace trainer::mpi {

int serve_worker(MpiSession& session, const WorkerEvaluatorFactory& factory,
                 const std::shared_ptr<spdlog::logger>& log) {
  session.send(0, kHello,
               nlohmann::json::to_msgpack(nlohmann::json{
                   {"host", session.host()}, {"pid", static_cast<long>(getpid())}, {"cores", usable_cores()}}));
  std::map<int, std::shared_ptr<Evaluator>> evaluators;
  std::unique_ptr<BatchPool> pool;
  try {
    for (;;) {
      bool any = false;
      while (auto m = session.poll(0)) {
        any = true;
        if (m->tag == kStop) return 0;  // the pool's destructor lets the batches in hand finish
        if (m->tag == kConfigure) {
          const auto j = nlohmann::json::from_msgpack(m->bytes);
          const int jobs = j.at("jobs").get<int>();
          if (!pool || pool->threads() != jobs) pool = std::make_unique<BatchPool>(jobs);
          evaluators[j.at("evaluator").get<int>()] = factory(j.at("config"));
          if (log)
            log->debug("rank {}: evaluator {} configured, {} threads", session.rank(), j.at("evaluator").get<int>(),
                       jobs);
        } else if (m->tag == kBatch) {
          Batch b = decode_batch(m->bytes);
          const auto it = evaluators.find(b.evaluator);
          if (it == evaluators.end() || !pool) {
            BatchResult r;
            r.id = b.id;
            r.error = "batch for evaluator " + std::to_string(b.evaluator) + ", which was never configured";
            session.send(0, kResult, encode_result(r));
            continue;
          }
          pool->submit(std::move(b), it->second);
        } else {
          throw std::runtime_error("unexpected message tag " + std::to_string(m->tag) + " from rank 0");
        }
      }
      if (pool) {
        for (const BatchResult& r : pool->take_done(std::chrono::microseconds(any ? 0 : 500))) {
          session.send(0, kResult, encode_result(r));
        }
      } else if (!any) {
        std::this_thread::sleep_for(std::chrono::microseconds(500));
      }
    }
  } catch (const std::exception& e) {
    if (log) log->error("rank {} on {}: {}", session.rank(), session.host(), e.what());
    return 1;
  }
}

}  // namespace trainer::mpi
