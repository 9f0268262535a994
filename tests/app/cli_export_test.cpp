// drillcal-cli export end to end: every format reads back, the gate refuses and records overrides,
// bad input exits 2 with one line.
#include "core/codec/json_codec.h"
#include "core/export/frame_export.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "tests/app/bad_input.h"
#include "tests/app/run_process.h"
#include "tests/app/test_users.h"

#include <catch2/catch.hpp>

#include <filesystem>

namespace drillcal::robot_export {
namespace {

using testing::ExpectBadInput;
using testing::ProcessResult;
using testing::RunProgram;
using testing::RunProgramWithInput;

// A users file with the test engineer and operator (tests/app/test_users.h), made once per
// process and removed with its lock file at the end.
struct TestUsers {
  std::string path = testing::TempFile("", ".users.json");
  TestUsers() {
    std::filesystem::remove(path);
    testing::MakeTestUsers(path);
  }
  ~TestUsers() {
    std::filesystem::remove(path);
    std::filesystem::remove(path + ".lock");
  }
};
const std::string& UsersFile() {
  static const TestUsers users;
  return users.path;
}

const Rigid3 kC = RigidFromXyzAbc(XyzAbc{1.234567891, -0.8, 0.5, 0.3, -0.1, 0.05});
const std::string kCArg = "1.234567891,-0.8,0.5,0.3,-0.1,0.05";

TEST_CASE("export --frame prints text that reads back in every format", "[cli][export]") {
  for (const char* f : {"kuka", "abb", "fanuc", "json", "csv"}) {
    INFO(f);
    const bool abb = std::string(f) == "abb";
    auto r =
        RunProgram("drillcal-cli", {"export", "--format", f, "--frame", kCArg, "--base-index", "4",
                                    "--name", abb ? "wobj_wing" : "WING-L", "--corrected-base",
                                    "2700.5,-500.25,-656,0.5,-0.25,179.5"});
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.empty());
    auto p = ParseExport(*ParseExportFormat(f), r.out);
    REQUIRE(p.ok());
    const Rigid3 nominal = RigidFromXyzAbc(XyzAbc{2700.5, -500.25, -656, 0.5, -0.25, 179.5});
    CHECK(CompareFrames(p->frame, kC * nominal).translation_mm < 1e-6);
    CHECK(CompareFrames(p->frame, kC * nominal).rotation_deg < 1e-6);
    REQUIRE(p->actual_from_nominal.has_value());
    CHECK(CompareFrames(*p->actual_from_nominal, kC).translation_mm < 1e-6);
    if (!abb) CHECK(p->base_index == 4);
  }
}

TEST_CASE("export refuses implausible frames unless an engineer overrides", "[cli][export]") {
  auto refused =
      RunProgram("drillcal-cli", {"export", "--format", "kuka", "--frame", "0,0,0,2.5,0,0"});
  CHECK(refused.exit_code == 1);
  CHECK(refused.out.empty());
  CHECK(refused.err.find("refused: the correction rotation of 2.5000 deg") != std::string::npos);
  auto tighter = RunProgram(
      "drillcal-cli", {"export", "--format", "kuka", "--frame", kCArg, "--max-translation", "1"});
  CHECK(tighter.exit_code == 1);
  // The override is signed: NAME signs in against the users file with the password from stdin.
  auto override_by = [](const std::string& name, const std::string& input) {
    return RunProgramWithInput(
        "drillcal-cli",
        {"export", "--format", "kuka", "--frame", "0,0,0,2.5,0,0", "--override",
         "fixture rotated on purpose", "--engineer", name, "--users", UsersFile()},
        input);
  };
  auto wrong = override_by("E. Engineer", "not-the-password\n");
  CHECK(wrong.exit_code == 1);
  CHECK(wrong.out.empty());
  CHECK(wrong.err.find("Wrong password for E. Engineer") != std::string::npos);
  auto by_operator = override_by("O. Perator", "operator-pw-1\n");
  CHECK(by_operator.exit_code == 1);
  CHECK(by_operator.out.empty());
  CHECK(by_operator.err.find("O. Perator is an operator") != std::string::npos);
  auto unknown = override_by("Nobody", "whatever-pw\n");
  CHECK(unknown.exit_code == 1);
  CHECK(unknown.err.find("There is no user 'Nobody'") != std::string::npos);
  auto no_password = override_by("E. Engineer", "");
  CHECK(no_password.exit_code == 2);
  CHECK(no_password.out.empty());
  CHECK(no_password.err.find("No password on stdin for E. Engineer") != std::string::npos);
  auto forced = override_by("E. Engineer", "engineer-pw-1\n");
  INFO(forced.err);
  REQUIRE(forced.exit_code == 0);
  CHECK(forced.out.find("; plausibility override for export kuka by E. Engineer (engineer): "
                        "fixture rotated on purpose") != std::string::npos);
  CHECK(forced.err.find("note: plausibility override") != std::string::npos);
  for (const ProcessResult* r : {&wrong, &by_operator, &forced}) {
    CHECK(r->out.find("engineer-pw-1") == std::string::npos);
    CHECK(r->err.find("engineer-pw-1") == std::string::npos);
    CHECK(r->err.find("not-the-password") == std::string::npos);
  }
  ExpectBadInput({"export", "--format", "kuka", "--frame", "0,0,0,2.5,0,0", "--override", "why"},
                 "go together");
}

TEST_CASE("export bad input exits 2 with one line", "[cli][export]") {
  ExpectBadInput({"export", "--format", "kuka"}, "give either --frame");
  ExpectBadInput({"export", "--format", "kuka", "--frame", kCArg, "--session", "x.drillcal"},
                 "give either --frame");
  ExpectBadInput({"export", "--format", "step", "--frame", kCArg}, "--format must be");
  ExpectBadInput({"export", "--format", "kuka", "--frame", "1,2,3"}, "expected six numbers");
  ExpectBadInput({"export", "--format", "kuka", "--frame", "1,2,3,4,5,nan"},
                 "expected six numbers");
  ExpectBadInput({"export", "--format", "kuka", "--frame", "1;2;3;4;5;6"}, "expected six numbers");
  ExpectBadInput({"export", "--format", "kuka", "--frame", kCArg, "--base-index", "33"}, "1..32");
  ExpectBadInput({"export", "--format", "fanuc", "--frame", kCArg, "--base-index", "12"}, "1..9");
  ExpectBadInput({"export", "--format", "abb", "--frame", kCArg, "--name", "9lives"},
                 "RAPID identifier");
  ExpectBadInput({"export", "--format", "kuka", "--frame", kCArg, "--corrected-base", "1,2"},
                 "--corrected-base");
  ExpectBadInput({"export", "--format", "kuka", "--session", "/nonexistent/s.drillcal"},
                 "no such file");
}

TEST_CASE("export --session takes the newest or a chosen base-detection result", "[cli][export]") {
  const std::string path = testing::TempFile("", ".drillcal");
  std::filesystem::remove(path);
  {
    auto w = session::SessionWriter::Create(path, session::SessionMetadata{});
    REQUIRE(w.ok());
    BaseDetectionSummary s;
    s.actual_from_nominal = kC;
    Acceptance green;
    REQUIRE(
        (*w)->AddResult(session::Step::kBaseDetection, "lsq", {}, codec::ToJson(s), green).ok());
    s.actual_from_nominal = RigidFromXyzAbc(XyzAbc{3, 0, 0, 0, 0, 0});
    Acceptance red;
    red.Raise(Verdict::kRed, "rms 0.3 mm above 0.15 mm");
    REQUIRE(
        (*w)->AddResult(session::Step::kBaseDetection, "direct", {}, codec::ToJson(s), red).ok());
  }
  auto newest = RunProgram("drillcal-cli", {"export", "--format", "json", "--session", path});
  CHECK(newest.exit_code == 1);
  CHECK(newest.err.find("verdict red: rms 0.3 mm above 0.15 mm") != std::string::npos);
  auto first = RunProgram("drillcal-cli",
                          {"export", "--format", "json", "--session", path, "--result", "1"});
  REQUIRE(first.exit_code == 0);
  auto p = ParseExport(ExportFormat::kJson, first.out);
  REQUIRE(p.ok());
  CHECK(CompareFrames(p->frame, kC).translation_mm < 1e-12);
  CHECK(first.out.find("result 1 (lsq, green)") != std::string::npos);
  // An operator may not accept a red result: refused, nothing recorded.
  auto red_by = [&](const std::string& name, const std::string& input) {
    return RunProgramWithInput(
        "drillcal-cli",
        {"export", "--format", "kuka", "--session", path, "--override",
         "re-measured by hand, within tolerance", "--engineer", name, "--users", UsersFile()},
        input);
  };
  const std::size_t audited_before = [&] {
    auto r = session::SessionReader::Open(path);
    REQUIRE(r.ok());
    auto audit = (*r)->AuditLog();
    REQUIRE(audit.ok());
    return audit->size();
  }();
  auto by_operator = red_by("O. Perator", "operator-pw-1\n");
  CHECK(by_operator.exit_code == 1);
  CHECK(by_operator.out.empty());
  CHECK(by_operator.err.find("only an engineer or an administrator may accept a result that is "
                             "not green") != std::string::npos);
  {
    auto r = session::SessionReader::Open(path);
    REQUIRE(r.ok());
    auto audit = (*r)->AuditLog();
    REQUIRE(audit.ok());
    CHECK(audit->size() == audited_before);
  }
  auto forced = red_by("E. Engineer", "engineer-pw-1\n");
  INFO(forced.err);
  REQUIRE(forced.exit_code == 0);
  auto r = session::SessionReader::Open(path);
  REQUIRE(r.ok());
  auto audit = (*r)->AuditLog();
  REQUIRE(audit.ok());
  CHECK(audit->back().who == "E. Engineer (engineer)");
  CHECK(audit->back().what ==
        "export of a red result overridden: re-measured by hand, within tolerance");
  ExpectBadInput({"export", "--format", "kuka", "--session", path, "--result", "7"},
                 "no base-detection result with that id");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace drillcal::robot_export
