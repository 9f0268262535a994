#pragma once

// `drillcal-cli sim serve` as a child process for the CLI device tests: started, its ports read
// from its output, stopped with SIGTERM (tests only).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <string>
#include <thread>
#include <vector>

namespace drillcal::testing {

class SimServer {
 public:
  explicit SimServer(const std::vector<std::string>& extra_args = {}) {
    int out_pipe[2];
    if (pipe(out_pipe) != 0) return;
    const std::string exe = std::string(DRILLCAL_BIN_DIR) + "/drillcal-cli";
    std::vector<std::string> args = {exe, "sim", "serve"};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out_pipe[1], 1);
      close(out_pipe[0]);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(exe.c_str(), argv.data());
      _exit(127);
    }
    close(out_pipe[1]);
    out_ = out_pipe[0];
    std::string text;
    char buf[256];
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (text.find("stop with Ctrl-C") == std::string::npos &&
           std::chrono::steady_clock::now() < deadline) {
      const ssize_t n = read(out_, buf, sizeof(buf));
      if (n <= 0) break;
      text.append(buf, static_cast<size_t>(n));
    }
    std::smatch m;
    if (std::regex_search(text, m, std::regex("kuka (127\\.0\\.0\\.1:[0-9]+)"))) kuka_ = m[1];
  }
  ~SimServer() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (out_ >= 0) close(out_);
  }
  SimServer(const SimServer&) = delete;
  SimServer& operator=(const SimServer&) = delete;

  // "127.0.0.1:PORT" of the KUKAVARPROXY server ("" when it did not start).
  const std::string& kuka() const { return kuka_; }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string kuka_;
};

}  // namespace drillcal::testing
