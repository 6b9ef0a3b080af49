// MpiSession over MPI's C API: start, point-to-point byte messages, stop and abort.
#include "trainer/mpi/mpi_session.hpp"

#include <mpi.h>
#include <sched.h>
#include <unistd.h>

#include <cstdlib>
#include <list>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace trainer::mpi {

int usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 0;
  return CPU_COUNT(&set);
}

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

struct MpiSession::PendingSends {
  struct One {
    MPI_Request request = MPI_REQUEST_NULL;
    std::vector<std::uint8_t> bytes;
  };
  std::list<One> sends;  // a list: MPI keeps pointers to each buffer until its send completes
};

MpiSession::MpiSession(int rank, int size, std::string host)
    : pending_(std::make_unique<PendingSends>()), rank_(rank), size_(size), host_(std::move(host)) {}

std::unique_ptr<MpiSession> MpiSession::from_environment(int* argc, char*** argv) {
  if (!launched_by_mpi()) return nullptr;
  int provided = 0;
  if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Init_thread failed");
  }
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("this MPI library cannot run with threads (MPI_THREAD_FUNNELED not provided)");
  }
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  char name[MPI_MAX_PROCESSOR_NAME] = {};
  int length = 0;
  MPI_Get_processor_name(name, &length);
  return std::unique_ptr<MpiSession>(new MpiSession(rank, size, std::string(name, static_cast<std::size_t>(length))));
}

MpiSession::~MpiSession() {
  if (rank_ == 0) {
    for (int r = 1; r < size_; ++r) post(r, kStop, {});
  }
  for (auto& one : pending_->sends) MPI_Wait(&one.request, MPI_STATUS_IGNORE);
  MPI_Finalize();
}

void MpiSession::post(int dest, int tag, std::vector<std::uint8_t> bytes) {
  auto& one = pending_->sends.emplace_back();
  one.bytes = std::move(bytes);
  const int rc = MPI_Isend(one.bytes.data(), static_cast<int>(one.bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD,
                           &one.request);
  if (rc != MPI_SUCCESS) {
    pending_->sends.pop_back();
    throw std::runtime_error("MPI_Isend to rank " + std::to_string(dest) + " failed");
  }
}

std::size_t MpiSession::progress() {
  for (auto it = pending_->sends.begin(); it != pending_->sends.end();) {
    int done = 0;
    MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
    it = done ? pending_->sends.erase(it) : std::next(it);
  }
  return pending_->sends.size();
}

void MpiSession::send(int dest, int tag, const std::vector<std::uint8_t>& bytes) const {
  const int rc = MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD);
  if (rc != MPI_SUCCESS) throw std::runtime_error("MPI_Send to rank " + std::to_string(dest) + " failed");
}

namespace {

Message receive_probed(const MPI_Status& status) {
  Message m;
  m.source = status.MPI_SOURCE;
  m.tag = status.MPI_TAG;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  m.bytes.resize(static_cast<std::size_t>(count));
  MPI_Status got;
  if (MPI_Recv(m.bytes.data(), count, MPI_BYTE, m.source, m.tag, MPI_COMM_WORLD, &got) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Recv from rank " + std::to_string(m.source) + " failed");
  }
  return m;
}

}  // namespace

std::optional<Message> MpiSession::poll(int source) const {
  int flag = 0;
  MPI_Status status;
  if (MPI_Iprobe(source < 0 ? MPI_ANY_SOURCE : source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Iprobe failed");
  }
  if (!flag) return std::nullopt;
  return receive_probed(status);
}

Message MpiSession::receive(int source) const {
  MPI_Status status;
  if (MPI_Probe(source < 0 ? MPI_ANY_SOURCE : source, MPI_ANY_TAG, MPI_COMM_WORLD, &status) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Probe failed");
  }
  return receive_probed(status);
}

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; in case a library's does
}

const std::vector<RankInfo>& MpiSession::workers() {
  if (!workers_) {
    std::vector<RankInfo> all(static_cast<std::size_t>(std::max(size_ - 1, 0)));
    for (int r = 1; r < size_; ++r) {
      const Message m = receive(r);
      if (m.tag != kHello) throw std::runtime_error("rank " + std::to_string(r) + " did not start with a hello");
      const auto j = nlohmann::json::from_msgpack(m.bytes);
      all[static_cast<std::size_t>(r - 1)] =
          RankInfo{r, j.at("host").get<std::string>(), j.at("pid").get<long>(), j.value("cores", 0)};
    }
    workers_ = std::move(all);
  }
  return *workers_;
}

}  // namespace trainer::mpi
