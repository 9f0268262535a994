// drillcal-cli session list / show / resolve / check end to end.
#include "core/codec/json_codec.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "core/session/sqlite_db.h"
#include "tests/app/bad_input.h"
#include "tests/app/run_process.h"
#include "tests/app/test_users.h"
#include "tests/core/session/session_test_util.h"
#include "tests/core/session/synthetic_session.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>
#include <vector>

namespace drillcal::session {
namespace {

using drillcal::testing::ExpectBadInput;
using drillcal::testing::ProcessResult;
using drillcal::testing::RunProgram;
using drillcal::testing::RunProgramWithInput;

// A users file with the test engineer and operator (tests/app/test_users.h), made once.
const std::string& UsersFile() {
  static const test::TempDir dir;
  static const std::string path = [] {
    const std::string p = dir.File("users.json");
    drillcal::testing::MakeTestUsers(p);
    return p;
  }();
  return path;
}

// `drillcal-cli session resolve args...` signed by `engineer` with `password` on stdin.
ProcessResult Resolve(std::vector<std::string> args,
                      const std::string& engineer = drillcal::testing::kTestEngineer,
                      const std::string& password = drillcal::testing::kTestEngineerPassword) {
  args.insert(args.begin(), {"session", "resolve"});
  args.insert(args.end(), {"--engineer", engineer, "--users", UsersFile()});
  return RunProgramWithInput("drillcal-cli", args, password.empty() ? "" : password + "\n");
}

// A signed re-solve that is bad input: exit 2, one line on stderr containing `says`, no output.
void ExpectBadResolve(const std::vector<std::string>& args, const std::string& says) {
  const ProcessResult r = Resolve(args);
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.find(says) != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

std::string MakeSession(const test::TempDir& dir, const std::string& name,
                        const std::string& cell) {
  const std::string path = dir.File(name);
  SessionMetadata m;
  m.cell = cell;
  m.workpiece = "WING-L";
  m.operator_name = "Anna";
  m.planned_steps = {Step::kBaseDetection, Step::kExport};
  auto w = SessionWriter::Create(path, m);
  REQUIRE(w.ok());
  test::StoreBaseDetection(**w, test::MakeSyntheticBase());
  return path;
}

TEST_CASE("session check: exit 0 with the resume step, 1 for damage, never modifies",
          "[cli][session]") {
  test::TempDir dir;
  const std::string good = MakeSession(dir, "good.drillcal", "Cell 3");
  auto ok = RunProgram("drillcal-cli", {"session", "check", good});
  CHECK(ok.exit_code == 0);
  CHECK(ok.out.find("intact, schema v2, 6 measurements, 0 results; resume at base_detection (6 "
                    "measurements") != std::string::npos);
  auto js = RunProgram("drillcal-cli", {"session", "check", good, "--json"});
  REQUIRE(js.exit_code == 0);
  const auto j = nlohmann::json::parse(js.out);
  CHECK(j["ok"] == true);
  CHECK(j["resume"]["step"] == "base_detection");

  const std::string bad = dir.File("bad.drillcal");
  std::string bytes = test::ReadBytes(good);
  test::WriteBytes(bad, bytes.substr(0, bytes.size() / 2 + 17));
  const auto before = test::SnapshotDir(dir.path());
  auto damaged = RunProgram("drillcal-cli", {"session", "check", bad});
  CHECK(damaged.exit_code == 1);
  CHECK(damaged.err.find("truncated or damaged") != std::string::npos);
  auto damaged_json = RunProgram("drillcal-cli", {"session", "check", bad, "--json"});
  CHECK(damaged_json.exit_code == 1);
  CHECK(nlohmann::json::parse(damaged_json.out)["code"] == "corrupt");
  test::WriteBytes(dir.File("text.drillcal"), "hello\n");
  auto foreign = RunProgram("drillcal-cli", {"session", "check", dir.File("text.drillcal")});
  CHECK(foreign.exit_code == 1);
  CHECK(foreign.err.find("not an SQLite database") != std::string::npos);
  CHECK(test::HashFile(bad) == test::HashFile(bad));
  auto after = test::SnapshotDir(dir.path());
  after.erase("text.drillcal");
  CHECK(after == before);
  ExpectBadInput({"session", "check", dir.File("missing.drillcal")}, "no such file");
  ExpectBadInput({"session", "check"}, "FILE is required");
}

TEST_CASE("session list filters and prints JSON", "[cli][session]") {
  test::TempDir dir;
  MakeSession(dir, "a.drillcal", "Cell 3 / KR500");
  MakeSession(dir, "b.drillcal", "Cell 7 / KR1000");
  auto all = RunProgram("drillcal-cli", {"session", "list", dir.path()});
  REQUIRE(all.exit_code == 0);
  CHECK(all.out.find("2 session(s)") != std::string::npos);
  auto one =
      RunProgram("drillcal-cli", {"session", "list", dir.path(), "--cell", "kr1000", "--json"});
  REQUIRE(one.exit_code == 0);
  const auto j = nlohmann::json::parse(one.out);
  REQUIRE(j.size() == 1);
  CHECK(j[0]["cell"] == "Cell 7 / KR1000");
  CHECK(j[0]["resume"]["step"] == "base_detection");
  ExpectBadInput({"session", "list", dir.path(), "--verdict", "blue"}, "--verdict must be");
  ExpectBadInput({"session", "list", dir.path(), "--from", "yesterday"}, "YYYY-MM-DD");
  ExpectBadInput({"session", "list", dir.File("none")}, "is not a folder");
}

TEST_CASE("session resolve stores a new result and show displays it", "[cli][session]") {
  test::TempDir dir;
  const std::string path = MakeSession(dir, "s.drillcal", "Cell 3");
  auto lsq = Resolve({path, "--method", "lsq"});
  INFO(lsq.err);
  REQUIRE(lsq.exit_code == 0);
  CHECK(lsq.out.find("stored result 1 (lsq)") != std::string::npos);
  CHECK(lsq.out.find("X       1.2000  Y      -0.8000  Z       0.5000") != std::string::npos);
  auto direct = Resolve({path, "--method", "direct", "--check-holes", "P4", "--json"});
  REQUIRE(direct.exit_code == 0);
  const auto j = nlohmann::json::parse(direct.out);
  CHECK(j["result_id"] == 2);
  CHECK(j["derived_from"] == 1);
  CHECK(j["summary"]["method"] == "direct");
  auto show = RunProgram("drillcal-cli", {"session", "show", path, "--json"});
  REQUIRE(show.exit_code == 0);
  const auto s = nlohmann::json::parse(show.out);
  CHECK(s["results"].size() == 2);
  CHECK(s["measurements"].size() == 6);
  CHECK(s["measurements"][2]["kind"] == "hole_observation");
  CHECK(s["measurements"][2]["image_png_bytes"].get<int>() > 0);
  CHECK(s["results"][1]["derived_from"] == 1);
  auto text = RunProgram("drillcal-cli", {"session", "show", path});
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("re-solved base detection with method direct as result 2") !=
        std::string::npos);
  ExpectBadInput({"session", "resolve", path}, "--method is required");
  ExpectBadInput({"session", "resolve", path, "--method", "lsq"}, "--engineer is required");
  ExpectBadResolve({path, "--method", "magic"}, "--method must be");
  ExpectBadResolve({path, "--method", "lsq", "--check-holes", "P9"}, "'P9'");
  ExpectBadResolve({path, "--method", "lsq", "--loss", "huber", "--loss-scale", "-1"},
                   "loss_scale_mm");
  ExpectBadResolve({path, "--method", "lsq", "--who", "E. Engineer"}, "--who is gone");
  ExpectBadInput({"session", "show", dir.File("none.drillcal")}, "no such file");
  // Bad attempts added nothing.
  auto r = SessionReader::Open(path);
  REQUIRE(r.ok());
  CHECK((*r)->Results()->size() == 2);
}

TEST_CASE("session resolve is signed by an engineer whose password is read from stdin",
          "[cli][session]") {
  test::TempDir dir;
  const std::string path = MakeSession(dir, "s.drillcal", "Cell 3");
  const auto before = test::HashFile(path);
  // Refused: nothing is stored, the file is unchanged, no password appears anywhere.
  const ProcessResult by_operator =
      Resolve({path, "--method", "lsq"}, drillcal::testing::kTestOperator,
              drillcal::testing::kTestOperatorPassword);
  CHECK(by_operator.exit_code == 1);
  CHECK(by_operator.out.empty());
  CHECK(by_operator.err.find("O. Perator is an operator: only an engineer or an administrator "
                             "may re-solve a base detection") != std::string::npos);
  const ProcessResult wrong =
      Resolve({path, "--method", "lsq"}, drillcal::testing::kTestEngineer, "not-the-password");
  CHECK(wrong.exit_code == 1);
  CHECK(wrong.err.find("Wrong password for E. Engineer") != std::string::npos);
  const ProcessResult unknown = Resolve({path, "--method", "lsq"}, "Nobody", "whatever-pw");
  CHECK(unknown.exit_code == 1);
  CHECK(unknown.err.find("There is no user 'Nobody'") != std::string::npos);
  const ProcessResult none =
      Resolve({path, "--method", "lsq"}, drillcal::testing::kTestEngineer, "");
  CHECK(none.exit_code == 2);
  CHECK(none.err.find("No password on stdin for E. Engineer") != std::string::npos);
  const ProcessResult no_store =
      RunProgramWithInput("drillcal-cli",
                          {"session", "resolve", path, "--method", "lsq", "--engineer",
                           drillcal::testing::kTestEngineer, "--users", dir.File("none.json")},
                          "engineer-pw-1\n");
  CHECK(no_store.exit_code == 2);
  CHECK(no_store.err.find("No user is set up on this PC") != std::string::npos);
  CHECK(test::HashFile(path) == before);
  for (const ProcessResult* r : {&by_operator, &wrong, &unknown}) {
    for (const char* secret : {"operator-pw-1", "not-the-password", "whatever-pw"}) {
      CHECK(r->out.find(secret) == std::string::npos);
      CHECK(r->err.find(secret) == std::string::npos);
    }
  }
  // Signed: the audit entry and the new result name the verified engineer and role.
  const ProcessResult ok = Resolve({path, "--method", "lsq"});
  INFO(ok.err);
  REQUIRE(ok.exit_code == 0);
  auto r = SessionReader::Open(path);
  REQUIRE(r.ok());
  auto audit = (*r)->AuditLog();
  REQUIRE(audit.ok());
  REQUIRE_FALSE(audit->empty());
  CHECK(audit->back().who == "E. Engineer (engineer)");
  CHECK(std::none_of(audit->begin(), audit->end(),
                     [](const AuditRecord& a) { return a.who == "O. Perator"; }));
}

TEST_CASE("session resolve starts from the options of the newest result", "[cli][session]") {
  test::TempDir dir;
  const std::string path = MakeSession(dir, "s.drillcal", "Cell 3");
  REQUIRE(Resolve({path, "--method", "lsq", "--sigma", "0.01", "--check-holes", "P4"}).exit_code ==
          0);
  auto inherited = Resolve({path, "--method", "direct", "--json"});
  REQUIRE(inherited.exit_code == 0);
  const auto j = nlohmann::json::parse(inherited.out);
  CHECK(j["inherited"] == "options of result 1");
  CHECK(j["summary"].contains("covariance"));  // the inherited hole sigma
  REQUIRE(j["summary"]["check_residuals"].size() >= 1);
  bool p4_checked = false;
  for (const auto& c : j["summary"]["check_residuals"]) p4_checked |= c["id"] == "P4";
  CHECK(p4_checked);
  auto fresh = Resolve({path, "--method", "direct", "--fresh", "--json"});
  REQUIRE(fresh.exit_code == 0);
  const auto f = nlohmann::json::parse(fresh.out);
  CHECK(f["inherited"].is_null());
  CHECK_FALSE(f["summary"].contains("covariance"));
  ExpectBadResolve({path, "--method", "direct", "--ceres"}, "apply to --method lsq only");
}

TEST_CASE("session resolve of a v1 file writes a migrated copy", "[cli][session]") {
  test::TempDir dir;
  const std::string old = dir.File("old.drillcal");
  std::filesystem::copy_file(std::string(DRILLCAL_SESSION_FIXTURE_DIR) + "/session_v1.drillcal",
                             old);
  const auto hash = test::HashFile(old);
  auto out = Resolve({old, "--method", "two-hole", "--copy-to", dir.File("migrated.drillcal")});
  INFO(out.err);
  REQUIRE(out.exit_code == 0);
  CHECK(out.out.find("migrated to the copy") != std::string::npos);
  CHECK(test::HashFile(old) == hash);
  auto check = RunProgram("drillcal-cli", {"session", "check", dir.File("migrated.drillcal")});
  CHECK(check.exit_code == 0);
  CHECK(check.out.find("2 results") != std::string::npos);
}

// Names, sizes, hashes and modification times of every file in a folder.
struct FolderState {
  std::map<std::string, std::pair<std::uintmax_t, std::uint64_t>> files;
  std::map<std::string, std::filesystem::file_time_type> mtimes;
  bool operator==(const FolderState& o) const { return files == o.files && mtimes == o.mtimes; }
};

FolderState Snapshot(const std::string& dir) {
  FolderState s;
  s.files = test::SnapshotDir(dir);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    s.mtimes[e.path().filename().string()] = std::filesystem::last_write_time(e.path());
  return s;
}

std::string Names(const FolderState& s) {
  std::string out;
  for (const auto& [name, v] : s.files) out += name + " ";
  return out;
}

// The read-only commands, each run twice: the second answer equals the first.
void RunReadOnlyCommands(const std::string& dir, const std::string& path) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"session", "check", path},
        std::vector<std::string>{"session", "check", path, "--json"},
        std::vector<std::string>{"session", "show", path},
        std::vector<std::string>{"session", "show", path, "--json"},
        std::vector<std::string>{"session", "list", dir},
        std::vector<std::string>{"session", "list", dir, "--json"}}) {
    const auto first = RunProgram("drillcal-cli", args);
    const auto second = RunProgram("drillcal-cli", args);
    INFO(args[1] << " " << (args.size() > 3 ? args[3] : "") << "\nfirst: " << first.out << first.err
                 << "\nsecond: " << second.out << second.err);
    CHECK(first.exit_code == 0);
    CHECK(second.exit_code == first.exit_code);
    CHECK(second.out == first.out);
    CHECK(second.err == first.err);
  }
}

TEST_CASE("session check, show and list leave the folder exactly as they found it",
          "[cli][session]") {
  test::TempDir dir;
  const std::string path = MakeSession(dir, "s.drillcal", "Cell 3");

  SECTION("a session at rest (rollback journal)") {
    const auto before = Snapshot(dir.path());
    RunReadOnlyCommands(dir.path(), path);
    CHECK(Names(Snapshot(dir.path())) == Names(before));
    CHECK(Snapshot(dir.path()) == before);
  }

  SECTION("a WAL-mode file without its -wal and -shm (left by a writer, or copied alone)") {
    {
      // A writer that leaves WAL mode on: closing the last connection removes -wal and -shm but
      // the header keeps saying WAL.
      auto db = SqliteDb::Open(path, OpenMode::kReadWrite);
      REQUIRE(db.ok());
      auto mode = (*db)->QueryTextColumn("PRAGMA journal_mode=WAL");
      REQUIRE(mode.ok());
      REQUIRE(mode->front() == "wal");
    }
    REQUIRE_FALSE(std::filesystem::exists(path + "-wal"));
    REQUIRE_FALSE(std::filesystem::exists(path + "-shm"));
    REQUIRE(test::ReadBytes(path)[18] == 2);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // an mtime change would show
    const auto before = Snapshot(dir.path());
    RunReadOnlyCommands(dir.path(), path);
    INFO(Names(Snapshot(dir.path())));
    CHECK(Snapshot(dir.path()) == before);
    const auto check = RunProgram("drillcal-cli", {"session", "check", path});
    CHECK(check.out.find("-wal") == std::string::npos);  // no "open in another program" note
    CHECK(check.out.find("6 measurements") != std::string::npos);
  }

  SECTION("a session open in a writer (-wal and -shm present)") {
    auto w = SessionWriter::Open(path);
    REQUIRE(w.ok());
    REQUIRE((*w)->Audit("op", Step::kBaseDetection, "still measuring").ok());
    REQUIRE(std::filesystem::exists(path + "-wal"));
    REQUIRE(std::filesystem::exists(path + "-shm"));
    const auto names = Names(Snapshot(dir.path()));
    const auto main_bytes = test::HashFile(path);
    const auto main_mtime = std::filesystem::last_write_time(path);
    RunReadOnlyCommands(dir.path(), path);
    CHECK(Names(Snapshot(dir.path())) == names);
    CHECK(test::HashFile(path) == main_bytes);
    CHECK(std::filesystem::last_write_time(path) == main_mtime);
    const auto check = RunProgram("drillcal-cli", {"session", "check", path});
    CHECK(check.exit_code == 0);
    CHECK(check.out.find("note: a -wal journal lies next to the file") != std::string::npos);

    SECTION("copied with its -wal but without the -shm") {
      test::TempDir copy_dir;
      const std::string copy = copy_dir.File("copy.drillcal");
      std::filesystem::copy_file(path, copy);
      std::filesystem::copy_file(path + "-wal", copy + "-wal");
      const auto before = Snapshot(copy_dir.path());
      RunReadOnlyCommands(copy_dir.path(), copy);
      CHECK(Snapshot(copy_dir.path()) == before);
      auto show = RunProgram("drillcal-cli", {"session", "show", copy});
      CHECK(show.out.find("still measuring") != std::string::npos);  // the -wal content is read
    }
  }
}

TEST_CASE("session resolve --method lsq after a four-hole run and a two-hole run uses every hole",
          "[cli][session]") {
  test::TempDir dir;
  const std::string path = dir.File("runs.drillcal");
  auto data = test::MakeSyntheticBase();
  {
    auto w = SessionWriter::Create(path, SessionMetadata{});
    REQUIRE(w.ok());
    test::StoreBaseDetection(**w, data);  // the first run: P1..P4
    test::SyntheticBase two = data;
    two.nominal.holes.resize(2);
    two.captures.resize(2);
    test::StoreBaseDetection(**w, two);  // the two-hole run stores only P1, P2
  }
  auto lsq = Resolve({path, "--method", "lsq", "--json"});
  INFO(lsq.err);
  REQUIRE(lsq.exit_code == 0);
  const auto j = nlohmann::json::parse(lsq.out);
  CHECK(j["summary"]["fit_ids"].size() == 4);
  auto c = codec::FromJson<BaseDetectionSummary>(j["summary"]);
  REQUIRE(c.ok());
  CHECK(CompareFrames(c->actual_from_nominal, data.truth).translation_mm < 1e-6);
}

}  // namespace
}  // namespace drillcal::session
