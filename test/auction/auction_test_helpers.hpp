#pragma once
/// @file
/// Helpers of the auction tests: a child process (the real `auctioneer` binary), a test-unique
/// LCM URL, a temporary directory, and a loop that pumps AuctionClients until a condition holds.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "iq/auction/auction_client.hpp"

namespace iq::auction::test {

/// udpm://239.255.76.67:PORT?ttl=0 with a port unique to this test process and call, away from
/// the ports of the agent tests (77xx) and the default (7667).
inline std::string UniqueUrl() {
  static int counter = 0;
  const int port = 31000 + static_cast<int>((::getpid() * 16) % 16000) + (counter++ % 16);
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

/// A fresh directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "iq_auction_XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string File(const std::string& name, const std::string& content = "") const {
    const std::string p = (std::filesystem::path(path_) / name).string();
    if (!content.empty()) std::ofstream(p) << content;
    return p;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A child process with stdout and stderr redirected to files. The destructor sends SIGTERM,
/// then SIGKILL if it has not exited within 5 s, and reaps it: no process is left behind.
class Process {
 public:
  Process(const std::vector<std::string>& argv, const std::string& out_path, const std::string& err_path) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Process() { Stop(); }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  bool started() const { return pid_ > 0; }
  bool exited() const { return exited_; }
  int exit_code() const { return WIFEXITED(status_) ? WEXITSTATUS(status_) : -1; }

  /// Waits for the process to exit by itself, up to `max_s`. True if it did.
  bool WaitExit(double max_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(max_s);
    while (!exited_ && pid_ > 0) {
      const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
      if (r == pid_) { exited_ = true; break; }
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return exited_;
  }

  /// SIGTERM (the auctioneer then prints its summary and exits), SIGKILL after 5 s.
  void Stop() {
    if (pid_ <= 0 || exited_) return;
    ::kill(pid_, SIGTERM);
    if (!WaitExit(5.0)) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status_, 0);
      exited_ = true;
    }
  }

 private:
  pid_t pid_{-1};
  int status_{0};
  bool exited_{false};
};

/// Pumps `clients` until `done()` holds or `max_s` passed (a guard against hanging, not a
/// measurement). Returns done().
inline bool PumpUntil(const std::vector<AuctionClient*>& clients, const std::function<bool()>& done,
                      double max_s = 15.0) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(max_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    for (AuctionClient* c : clients) c->Handle(2);
  }
  return true;
}

}  // namespace iq::auction::test
