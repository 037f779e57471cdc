// graspd: the grasp-planning gRPC server. `graspd --help` lists every setting.
#include <malloc.h>
#include <pthread.h>
#include <signal.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "server/config/config_loader.h"
#include "server/graspd_server.h"
#include "server/idle_trim/idle_memory_trimmer.h"

int main(int argc, char** argv) {
  graspd::server::CommandLineOutcome cli = graspd::server::ParseServerCommandLine(argc, argv);
  if (!cli.config) {
    std::fprintf(cli.exit_code == 0 ? stdout : stderr, "%s\n", cli.message.c_str());
    return cli.exit_code;
  }

  // Every plan allocates a few frame-sized buffers (a 640x480 cloud is ~5 MB).
  // glibc would hand those straight back to the kernel (mmap / trim), and the
  // next request pays first-touch page faults on all of it: measured at 2-4x
  // the planning time on these VMs. Keep freed blocks in the heap instead; the
  // retained amount is bounded by the peak working set of the worker pool.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  // One heap for all threads. glibc gives threads their own arenas (up to 8 per
  // core), and malloc_trim returns only the main arena's top to the kernel: after
  // a burst of load the other arenas kept the peak (RSS 113 → 197 MiB, issue 9).
  // With one arena the idle trim brings RSS back to its level before the load;
  // small allocations stay lock-free in glibc's per-thread caches
  // (bench/RESULTS.md "Memory after load" has the throughput A/B). The standard
  // MALLOC_ARENA_MAX environment variable still wins.
  if (std::getenv("MALLOC_ARENA_MAX") == nullptr) mallopt(M_ARENA_MAX, 1);

  // Block the stop signals before any thread starts so that every thread
  // inherits the mask and only sigwait below receives them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  auto logger = std::make_shared<graspd::server::StructuredLogger>(cli.config->log_format,
                                                                   cli.config->log_level);
  // Renamed keys and flags still work for one release (config_deprecated_keys.h).
  for (const graspd::server::DeprecatedName& d : cli.deprecated) {
    logger->Log(graspd::server::LogSeverity::kWarn, "deprecated_config_key",
                {{"old", d.old_name},
                 {"new", d.new_name},
                 {"note", std::string("the old name is removed in the next release")}});
  }
  graspd::server::GraspdServer server(*cli.config, logger);
  graspd::Result<int> port = server.Start();
  if (!port.ok()) {
    logger->Log(graspd::server::LogSeverity::kError, "start_failed",
                {{"error", port.error().ToString()}});
    return 1;
  }
  // Gives the heap's peak back once the load is over (idle_memory_trimmer.h);
  // GRASPD_IDLE_TRIM=0 turns it off (for A/B load runs).
  std::optional<graspd::server::IdleMemoryTrimmer> trimmer;
  if (const char* env = std::getenv("GRASPD_IDLE_TRIM");
      env == nullptr || std::string(env) != "0") {
    trimmer.emplace(
        [&server] {
          const graspd::server::PlanningWorkerPool& pool = server.pool();
          return graspd::server::PoolActivity{pool.queued() == 0 && pool.running() == 0,
                                              pool.completed()};
        },
        graspd::server::ReleaseFreeHeap, std::chrono::milliseconds(1000),
        std::chrono::milliseconds(250));
  }
  // Machine-readable for scripts that start graspd on port 0.
  std::printf("graspd listening on port %d\n", *port);
  if (server.metrics_port() != 0) std::printf("graspd metrics on port %d\n", server.metrics_port());
  std::fflush(stdout);

  int signal_number = 0;
  sigwait(&stop_signals, &signal_number);
  logger->Log(graspd::server::LogSeverity::kInfo, "signal",
              {{"signal", std::string(signal_number == SIGTERM ? "SIGTERM" : "SIGINT")}});
  server.Shutdown();
  return 0;
}
