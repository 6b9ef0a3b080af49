// minisim_bench_client: five trivial synchronous clients against any server (minisim or rcssserver); prints cycles/s.
// Usage: minisim_bench_client [--port 6000] [--trainer-port 6001] [--cycles 20000] [--version 15]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "synch_clients.hpp"

int main(int argc, char** argv) {
  int port = 6000, trainer_port = 6001, version = 15;
  long long cycles = 20000;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s: expected a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--port")
      port = std::atoi(next());
    else if (a == "--trainer-port")
      trainer_port = std::atoi(next());
    else if (a == "--cycles")
      cycles = std::atoll(next());
    else if (a == "--version")
      version = std::atoi(next());
    else {
      std::printf(
          "Usage: minisim_bench_client [--port P] [--trainer-port P (0: no trainer)] [--cycles N] [--version V]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  try {
    minisim::bench::SynchClients clients(port, trainer_port, 3, 2, version);
    clients.run_cycles(10);
    const auto t0 = std::chrono::steady_clock::now();
    if (!clients.run_cycles(cycles)) {
      std::fprintf(stderr, "the server went silent\n");
      return 1;
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%lld cycles in %.3f s: %.0f cycles/s\n", cycles, s, static_cast<double>(cycles) / s);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "minisim_bench_client: %s\n", e.what());
    return 1;
  }
}
