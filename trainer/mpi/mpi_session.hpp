// MpiSession: MPI for the trainer's ranks when an MPI launcher (mpirun, srun) started the process.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace trainer::mpi {

/// Message tags of the trainer's ranks.
enum Tag : int {
  kHello = 1,      ///< worker -> 0: host and pid, once after start
  kConfigure = 2,  ///< 0 -> worker: an evaluator's settings (id, settings, GA config)
  kBatch = 3,      ///< 0 -> worker: requests to play
  kResult = 4,     ///< worker -> 0: their durations, or an error
  kStop = 5,       ///< 0 -> worker: leave
};

/// One received message.
struct Message {
  int source = 0;
  int tag = 0;
  std::vector<std::uint8_t> bytes;
};

/// What rank 0 knows of a worker rank (from its hello).
struct RankInfo {
  int rank = 0;
  std::string host;
  long pid = 0;
  int cores = 0;  ///< CPUs the rank may run on (its affinity mask: mpirun binds ranks to one core by default)
};

/// CPUs this process may run on.
int usable_cores();

/// MPI_COMM_WORLD for one process; only the thread that made it may call it (MPI_THREAD_FUNNELED).
class MpiSession {
 public:
  /// Initialises MPI when the environment shows a launcher (Open MPI, PMI or PMIx variables); null otherwise, so a
  /// trainer run without mpirun never touches MPI. Throws std::runtime_error when MPI cannot start.
  static std::unique_ptr<MpiSession> from_environment(int* argc, char*** argv);
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  /// Rank 0 tells every worker to stop (they finish the batch in hand first); then MPI_Finalize.
  ~MpiSession();

  int rank() const { return rank_; }
  int size() const { return size_; }
  const std::string& host() const { return host_; }

  /// Blocking send (it may wait for the receiver to take the message).
  void send(int dest, int tag, const std::vector<std::uint8_t>& bytes) const;
  /// Non-blocking send: returns at once, the bytes kept until delivered, so a receiver that hangs cannot hold the
  /// sender (which can then notice it and stop the job).
  void post(int dest, int tag, std::vector<std::uint8_t> bytes);
  /// Frees the posted sends that were delivered; returns how many are still on their way.
  std::size_t progress();
  /// A waiting message from `source` (-1: any), without blocking.
  std::optional<Message> poll(int source) const;
  /// The next message from `source` (-1: any), blocking.
  Message receive(int source) const;
  /// Ends every rank of the job at once (for a rank that hangs: MPI_Finalize would wait for it forever).
  [[noreturn]] void abort(int code) const;

  /// Rank 0: the workers' hellos, collected on first call (blocks until every worker has said hello).
  const std::vector<RankInfo>& workers();
  /// Rank 0: a new evaluator id (workers keep one evaluator per id).
  int next_evaluator_id() { return next_evaluator_id_++; }

 private:
  struct PendingSends;
  MpiSession(int rank, int size, std::string host);
  std::unique_ptr<PendingSends> pending_;
  int rank_ = 0;
  int size_ = 1;
  std::string host_;
  std::optional<std::vector<RankInfo>> workers_;
  int next_evaluator_id_ = 1;
};

/// True when the environment shows an MPI launcher.
bool launched_by_mpi();

}  // namespace trainer::mpi
