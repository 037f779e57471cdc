#pragma once
// The graspd executable started by a test: argv[0] = `binary`, stdout on a
// pipe the test reads line by line (the first is "graspd listening on port
// N"), stderr into `log_path`. The destructor kills and reaps a process the
// test did not stop. Not thread-safe; one per test.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "core/common/check.h"

extern char** environ;

namespace graspd::testing {

class GraspdProcess {
 public:
  GraspdProcess(const std::string& binary, const std::vector<std::string>& args,
                const std::string& log_path) {
    int out_pipe[2];
    GRASPD_CHECK(pipe(out_pipe) == 0);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log_path.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(binary.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    GRASPD_CHECK(posix_spawn(&pid_, binary.c_str(), &actions, nullptr, argv.data(), environ) == 0);
    posix_spawn_file_actions_destroy(&actions);
    close(out_pipe[1]);
    out_ = fdopen(out_pipe[0], "r");
  }
  GraspdProcess(const GraspdProcess&) = delete;
  GraspdProcess& operator=(const GraspdProcess&) = delete;
  ~GraspdProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (out_) fclose(out_);
  }

  // The next line of its stdout; std::nullopt once it closed stdout.
  std::optional<std::string> ReadLine() {
    char line[256] = {};
    if (fgets(line, sizeof line, out_) == nullptr) return std::nullopt;
    return std::string(line);
  }

  // SIGTERM, then waits; the raw waitpid status.
  int Terminate() {
    kill(pid_, SIGTERM);
    int status = 0;
    GRASPD_CHECK(waitpid(pid_, &status, 0) == pid_);
    pid_ = 0;
    return status;
  }

 private:
  pid_t pid_ = 0;
  FILE* out_ = nullptr;
};

}  // namespace graspd::testing
