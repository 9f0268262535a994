// Crash safety: a writer process is killed with SIGKILL at random points, many times; after each
// kill every measurement it acknowledged must be in the file, intact, and the resume step must
// match the step markers it acknowledged.
#include "core/session/session_check.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "tests/core/session/session_test_util.h"

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>
#include <thread>

namespace drillcal::session {
namespace {

const std::string kHelper = std::string(DRILLCAL_BIN_DIR) + "/session_crash_writer";

struct RunLog {
  std::vector<std::pair<std::int64_t, std::int64_t>> measurements;  // id, seq
  std::vector<std::pair<std::string, bool>> markers;                // step, completed
  bool opened = false;
  int exit_signal = 0;
  int exit_code = -1;
};

std::size_t CountLines(const std::string& out, const char* tag) {
  std::size_t n = 0;
  for (std::size_t pos = out.find(tag); pos != std::string::npos; pos = out.find(tag, pos + 1)) {
    if (pos == 0 || out[pos - 1] == '\n') ++n;
  }
  return n;
}

// Starts the helper and kills it with SIGKILL. With `after_lines` < 0 the kill comes `delay` after
// the start (start-up, creation, journal recovery); otherwise once the helper has reported the
// session open and `after_lines` measurements, plus `delay` (inside the write loop at a controlled
// point, whatever the machine load). Then parses what it acknowledged.
RunLog RunAndKill(const std::string& file, unsigned seed, std::chrono::microseconds delay,
                  int after_lines, std::chrono::microseconds* time_to_open = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::close(fds[0]);
    ::close(fds[1]);
    const std::string seed_text = std::to_string(seed);
    ::execl(kHelper.c_str(), kHelper.c_str(), file.c_str(), seed_text.c_str(),
            static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  ::close(fds[1]);
  std::string out;
  char buf[4096];
  if (after_lines >= 0) {
    // Wait (up to 10 s) for the "O" line and `after_lines` "M" lines, keeping what arrives.
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    bool opened = false;
    while (!(opened && CountLines(out, "M ") >= static_cast<std::size_t>(after_lines)) &&
           std::chrono::steady_clock::now() < give_up) {
      if (!opened && CountLines(out, "O ") > 0) {
        opened = true;
        if (time_to_open) {
          *time_to_open = std::chrono::duration_cast<std::chrono::microseconds>(
              std::chrono::steady_clock::now() - start);
        }
        continue;
      }
      pollfd p{fds[0], POLLIN, 0};
      if (::poll(&p, 1, 100) > 0) {
        const ssize_t n = ::read(fds[0], buf, sizeof(buf));
        if (n <= 0) break;
        out.append(buf, static_cast<std::size_t>(n));
      }
    }
  }
  std::this_thread::sleep_for(delay);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ssize_t n;
  while ((n = ::read(fds[0], buf, sizeof(buf))) > 0) out.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  RunLog log;
  if (WIFSIGNALED(status)) log.exit_signal = WTERMSIG(status);
  if (WIFEXITED(status)) log.exit_code = WEXITSTATUS(status);
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream f(line);
    std::string tag;
    f >> tag;
    if (tag == "O") log.opened = true;
    if (tag == "M") {
      std::int64_t id = 0, seq = 0;
      f >> id >> seq;
      log.measurements.emplace_back(id, seq);
    }
    if (tag == "S") {
      std::string step;
      int completed = 0;
      f >> step >> completed;
      log.markers.emplace_back(step, completed != 0);
    }
  }
  // A line cut by the kill mid-write would fail to parse; the helper writes whole lines with one
  // write(2) each, so every line is complete.
  return log;
}

// Resume step computed independently from a list of markers (latest marker per step wins).
std::string ExpectedResume(const std::vector<std::pair<std::string, bool>>& markers) {
  std::map<std::string, bool> done;
  for (const auto& [step, completed] : markers) done[step] = completed;
  for (Step s : AllSteps()) {
    if (!done[StepName(s)]) return StepName(s);
  }
  return "complete";
}

TEST_CASE("a writer killed at random points never loses an acknowledged measurement",
          "[session][crash]") {
  REQUIRE(std::filesystem::exists(kHelper));
  test::TempDir dir;
  const std::string file = dir.File("crash.drillcal");
  std::mt19937 rng(20240501);
  std::map<std::int64_t, std::int64_t> acked;         // id -> seq, over all runs
  std::vector<std::pair<std::string, bool>> markers;  // acknowledged markers, over all runs
  std::int64_t stored_before = 0;
  int kills = 0, kills_with_commits = 0, unacked_commits = 0;
  unsigned open_us = 20000;  // time the helper needs to open the session, measured as we go
  const int kRuns = 40;
  for (int run = 0; run < kRuns; ++run) {
    // One run in four is killed during start-up, open and journal recovery (within the time an
    // open took); the others inside the write loop after 0-8 acknowledged measurements plus 0-6 ms.
    const bool in_loop = run % 4 != 1;
    const int after_lines = in_loop ? static_cast<int>(rng() % 9) : -1;
    const auto delay = std::chrono::microseconds(in_loop ? rng() % 6000 : rng() % (open_us + 1));
    std::chrono::microseconds took{0};
    RunLog log = RunAndKill(file, static_cast<unsigned>(run), delay, after_lines, &took);
    if (took.count() > 0) open_us = static_cast<unsigned>(took.count());
    INFO("run " << run << " delay " << delay.count() << " us, exit code " << log.exit_code);
    REQUIRE(log.exit_code == -1);  // it did not fail on its own
    REQUIRE(log.exit_signal == SIGKILL);
    ++kills;
    if (!log.measurements.empty()) ++kills_with_commits;
    for (const auto& [id, seq] : log.measurements) acked[id] = seq;
    markers.insert(markers.end(), log.markers.begin(), log.markers.end());
    if (!std::filesystem::exists(file)) {
      REQUIRE(acked.empty());  // killed before the session file was created
      continue;
    }

    // Reopen read-only: integrity, every acknowledged record, resume step; the check must not
    // modify the file or its journal.
    const auto snapshot = test::SnapshotDir(dir.path());
    auto check = CheckSession(file);
    REQUIRE(check.ok());
    auto after = test::SnapshotDir(dir.path());
    for (const auto& [name, fingerprint] : snapshot) {
      if (name.size() > 4 && name.substr(name.size() - 4) == "-shm")
        continue;  // SQLite's transient index
      CHECK(after[name] == fingerprint);
    }
    auto reader = SessionReader::Open(file);
    REQUIRE(reader.ok());
    auto ms = (*reader)->Measurements();
    REQUIRE(ms.ok());
    std::map<std::int64_t, const MeasurementRecord*> by_id;
    for (const auto& m : *ms) by_id[m.id] = &m;
    for (const auto& [id, seq] : acked) {
      INFO("measurement " << id);
      REQUIRE(by_id.count(id) == 1);
      CHECK(by_id[id]->payload["seq"].get<std::int64_t>() == seq);
    }
    // The newest acknowledged measurements of this run carry intact images.
    for (const auto& [id, seq] : log.measurements) {
      auto png = (*reader)->Image(id);
      REQUIRE(png.ok());
      const cv::Mat img = cv::imdecode(*png, cv::IMREAD_UNCHANGED);
      REQUIRE_FALSE(img.empty());
      CHECK(img.at<std::uint8_t>(0, 0) == seq % 251);
    }
    // At most one measurement per run may be committed without having been acknowledged (killed
    // between COMMIT and the print); none may be missing or invented.
    const std::int64_t stored = static_cast<std::int64_t>(ms->size());
    const std::int64_t added = stored - stored_before;
    CHECK(added >= static_cast<std::int64_t>(log.measurements.size()));
    CHECK(added <= static_cast<std::int64_t>(log.measurements.size()) + 1);
    unacked_commits += static_cast<int>(added - static_cast<std::int64_t>(log.measurements.size()));
    for (const auto& m : *ms) acked.emplace(m.id, m.payload["seq"].get<std::int64_t>());
    stored_before = stored;

    // Markers: the stored ones are the acknowledged ones plus at most one more.
    auto events = (*reader)->StepEvents();
    REQUIRE(events.ok());
    REQUIRE(events->size() >= markers.size());
    REQUIRE(events->size() <= markers.size() + 1);
    for (std::size_t i = 0; i < markers.size(); ++i) {
      CHECK(StepName((*events)[i].step) == markers[i].first);
      CHECK((*events)[i].completed == markers[i].second);
    }
    if (events->size() > markers.size()) {
      markers.emplace_back(StepName(events->back().step), events->back().completed);
    }
    const std::string expected = ExpectedResume(markers);
    CHECK((check->resume.complete ? std::string("complete")
                                  : std::string(StepName(*check->resume.step))) == expected);
  }
  std::printf(
      "crash test: %d kills (%d with acknowledged commits), %zu measurements survived, %d "
      "committed but "
      "unacknowledged, final %s\n",
      kills, kills_with_commits, acked.size(), unacked_commits,
      CheckSession(file)->message.c_str());
  CHECK(kills_with_commits >= kRuns / 2);  // the kills really landed inside the write loop
  CHECK(acked.size() >= 100);

  // The last writer's journal is recovered by a normal open, and the file then closes clean.
  {
    auto w = SessionWriter::Open(file);
    REQUIRE(w.ok());
  }
  CHECK_FALSE(std::filesystem::exists(file + "-wal"));
  auto final_check = CheckSession(file);
  REQUIRE(final_check.ok());
  CHECK(final_check->counts.measurements == static_cast<std::int64_t>(acked.size()));
}

TEST_CASE("a writer killed while creating a session leaves no file or a complete one",
          "[session][crash]") {
  REQUIRE(std::filesystem::exists(kHelper));
  test::TempDir dir;
  std::mt19937 rng(7);
  // Calibrate: how long does start-up plus creation take on this machine right now?
  std::chrono::microseconds took{0};
  RunAndKill(dir.File("calibrate.drillcal"), 0, std::chrono::microseconds(0), 0, &took);
  REQUIRE(took.count() > 0);
  int complete = 0, absent = 0, recovered = 0;
  for (int run = 0; run < 12; ++run) {
    const std::string file = dir.File("new" + std::to_string(run) + ".drillcal");
    const auto delay = std::chrono::microseconds(took.count() / 3 + rng() % (took.count() + 1));
    RunLog log = RunAndKill(file, static_cast<unsigned>(run), delay, -1);
    REQUIRE(log.exit_signal == SIGKILL);
    if (std::filesystem::exists(file)) {
      ++complete;
      auto check = CheckSession(file);
      INFO(file << ": " << (check.ok() ? std::string("ok") : check.error().message));
      REQUIRE(check.ok());
      if (check->recovered_copy) ++recovered;
    } else {
      ++absent;
      CHECK_FALSE(log.opened);
      // A later attempt creates it normally (a stale .tmp is replaced).
      SessionMetadata meta;
      meta.cell = "retry";
      auto w = SessionWriter::Create(file, meta);
      REQUIRE(w.ok());
    }
  }
  std::printf(
      "creation kills: %d left a complete session (%d read through a recovered copy), %d left "
      "none\n",
      complete, recovered, absent);
}

}  // namespace
}  // namespace drillcal::session
