#pragma once

// Runs a program of build/bin with arguments and captures exit code, stdout and stderr (tests
// only).
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace drillcal::testing {

struct ProcessResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string ReadAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Runs `bin_dir/program args...` with `input` on stdin (nothing: /dev/null); waits for it.
inline ProcessResult RunProgramWithInput(const std::string& program,
                                         const std::vector<std::string>& args,
                                         const std::string& input,
                                         const std::string& bin_dir = DRILLCAL_BIN_DIR) {
  char out_t[] = "/tmp/drillcal_out_XXXXXX";
  char err_t[] = "/tmp/drillcal_err_XXXXXX";
  char in_t[] = "/tmp/drillcal_in_XXXXXX";
  const int fo = mkstemp(out_t), fe = mkstemp(err_t), fi = mkstemp(in_t);
  const ssize_t written = input.empty() ? 0 : write(fi, input.data(), input.size());
  (void)written;
  close(fi);
  const std::string exe = bin_dir + "/" + program;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fo, 1);
    dup2(fe, 2);
    std::FILE* in = std::fopen(input.empty() ? "/dev/null" : in_t, "r");
    if (in) dup2(fileno(in), 0);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  close(fo);
  close(fe);
  ProcessResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = ReadAll(out_t);
  r.err = ReadAll(err_t);
  std::remove(out_t);
  std::remove(err_t);
  std::remove(in_t);
  return r;
}

// Runs `bin_dir/program args...` with stdin from /dev/null; waits for it.
inline ProcessResult RunProgram(const std::string& program, const std::vector<std::string>& args,
                                const std::string& bin_dir = DRILLCAL_BIN_DIR) {
  return RunProgramWithInput(program, args, "", bin_dir);
}

// Lines of a text (a final line without newline counts).
inline int CountLines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n + (!text.empty() && text.back() != '\n');
}

// Writes `text` to a fresh temporary file and returns its path.
inline std::string TempFile(const std::string& text, const std::string& suffix = ".csv") {
  static int counter = 0;
  const std::string path =
      "/tmp/drillcal_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + suffix;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace drillcal::testing
