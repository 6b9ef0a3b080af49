// ChildProcess: spawn a program in its own process group with output to a file, poll it, and always reap it.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace trainer {

/// How a child ended.
struct ExitInfo {
  bool signalled = false;  ///< killed by a signal (then `code` is the signal number)
  int code = 0;            ///< exit status or signal number
  /// "exit status 3" / "signal 11".
  std::string describe() const;
  bool success() const { return !signalled && code == 0; }
};

/// A spawned child in its own process group; it gets SIGKILL if the trainer dies (PR_SET_PDEATHSIG, tied to the
/// spawning thread: stop it before that thread ends). The destructor kills its whole process group and reaps it.
class ChildProcess {
 public:
  /// Starts argv[0] (searched in PATH when it has no '/') in `cwd`, stdout and stderr appended to `log_path`.
  /// Throws std::runtime_error when it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
               const std::filesystem::path& log_path);
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();

  /// The exit information once the child has ended (without reaping it yet), nullopt while it runs.
  std::optional<ExitInfo> poll();
  /// Asks the group to stop (SIGTERM), waits up to `grace`, then SIGKILLs the group and reaps the child.
  ExitInfo stop(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::optional<ExitInfo> exit_;
};

/// `count` distinct free UDP ports on 127.0.0.1 (bound together, then released).
std::vector<int> pick_free_udp_ports(int count);

}  // namespace trainer
