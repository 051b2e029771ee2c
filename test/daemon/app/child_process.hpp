#pragma once
// A program run as a child process, its output collected in a file, for tests of command-line
// tools: its exit status, what it printed, and signals sent to it while it runs.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace lrodom::test {

class ChildProcess {
 public:
  // Starts `program` with `args`; stdout and stderr both go to `output_path`.
  ChildProcess(const std::string& program, const std::vector<std::string>& args,
               std::string output_path)
      : output_path_(std::move(output_path)) {
    std::vector<std::string> all{program};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, output_path_.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    spawned_ = posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ) == 0;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~ChildProcess() {
    if (spawned_ && !status_) {
      ::kill(pid_, SIGKILL);
      wait_for(std::chrono::seconds(10));
    }
    std::remove(output_path_.c_str());
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool spawned() const { return spawned_; }
  void signal(int sig) const { ::kill(pid_, sig); }

  // The exit code once it has exited within `limit`; -signal when a signal ended it; nullopt
  // while it still runs.
  std::optional<int> wait_for(std::chrono::milliseconds limit) {
    if (status_) return status_;
    const auto deadline = std::chrono::steady_clock::now() + limit;
    for (;;) {
      int raw = 0;
      if (::waitpid(pid_, &raw, WNOHANG) == pid_) {
        status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw);
        return status_;
      }
      if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  std::string output() const {
    std::ifstream in(output_path_);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::string output_path_;
  pid_t pid_ = -1;
  bool spawned_ = false;
  std::optional<int> status_;
};

}  // namespace lrodom::test
