// OpenSession: a session file with its state and runner opened, resumed, written from and closed as
// one object; the robot write of a stored frame goes only to this session's frames and is audited.
#include "core/workflow/open_session.h"

#include "core/session/session_reader.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/sim_cell_io.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

std::string TempSession(const std::string& name) {
  const std::string path =
      "/tmp/drillcal_open_" + name + "_" + std::to_string(::getpid()) + ".drillcal";
  std::remove(path.c_str());
  return path;
}

// A controller that keeps what it is sent (as REAL) and counts the calls.
struct FakeController : robot_export::FrameWriter {
  int writes = 0, reads = 0;
  XyzAbc stored;
  std::string Describe() const override { return "fake KRC"; }
  Result<XyzAbc> WriteBase(int, const XyzAbc& base, const std::string&) override {
    ++writes;
    auto f = [](double v) { return static_cast<double>(static_cast<float>(v)); };
    stored = XyzAbc{f(base.x), f(base.y), f(base.z), f(base.a), f(base.b), f(base.c)};
    return stored;
  }
  Result<XyzAbc> ReadBase(int) override {
    ++reads;
    return stored;
  }
};

// A new session of `cell` with every step run.
std::unique_ptr<OpenSession> MeasuredSession(const std::string& path, sim::VirtualCell& cell) {
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  NewSession n{cfg.cell_name, cfg.workpiece_name, "open test"};
  auto s = OpenSession::Create(path, n, cfg);
  REQUIRE(s.ok());
  SimCellIo io(cell);
  auto run = (*s)->runner().RunAll(io);
  if (!run) FAIL(run.error().message);
  return std::move(*s);
}

std::vector<session::AuditRecord> AuditOf(const std::string& path) {
  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  auto log = (*reader)->AuditLog();
  REQUIRE(log.ok());
  return *log;
}

}  // namespace

TEST_CASE("A session for another cell than the configuration file's is refused, no file made") {
  sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  const std::string path = TempSession("cell");
  NewSession n{"cell B", "part", "open test"};
  auto s = OpenSession::Create(path, n, cfg, "cell A");
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().message.find("\"cell A\"") != std::string::npos);
  CHECK(s.error().message.find("\"cell B\"") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(path));
  // The same names with surrounding blanks are the same cell.
  auto ok = OpenSession::Create(path, NewSession{" cell A ", "part", "open test"}, cfg, "cell A");
  CHECK(ok.ok());
  std::remove(path.c_str());
}

TEST_CASE("A session's folder is created and its operator is the one who records") {
  sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  const std::string dir = "/tmp/drillcal_open_dir_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  const std::string path = dir + "/a/b/s.drillcal";
  auto s = OpenSession::Create(path, NewSession{cfg.cell_name, "part", "Kim"}, cfg);
  REQUIRE(s.ok());
  CHECK((*s)->who() == "Kim");
  CHECK((*s)->restored() == nullptr);
  REQUIRE((*s)->Close().ok());
  CHECK(std::filesystem::exists(path));
  std::filesystem::remove_all(dir);
}

TEST_CASE("A robot write goes only to this session's frames and completes the export step") {
  sim::VirtualCell cell_a(sim::VirtualCellConfig::Default());
  const std::string path_a = TempSession("write_a"), path_b = TempSession("write_b");
  auto a = MeasuredSession(path_a, cell_a);
  const auto frame_a = a->state().DefaultExport();
  REQUIRE(frame_a.has_value());
  REQUIRE(a->Close().ok());
  a.reset();

  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = 99;
  sim::VirtualCell cell_b(vc);
  auto b = MeasuredSession(path_b, cell_b);
  FakeController robot;
  int asked = 0;
  auto yes = [&](const robot_export::WritePreview&) {
    ++asked;
    return true;
  };
  SECTION("the previous session's path is refused, nothing read or written") {
    auto w = b->WriteToRobot(robot, path_a, frame_a->ref, std::nullopt, yes, {});
    REQUIRE_FALSE(w.outcome.ok());
    CHECK(w.outcome.error().code == ErrorCode::kRefused);
    CHECK(robot.writes == 0);
    CHECK(robot.reads == 0);
    CHECK(asked == 0);
  }
  SECTION("the controller refusing a write now is audited, nothing written") {
    const auto ref = b->state().DefaultExport()->ref;
    auto w = b->WriteToRobot(robot, path_b, ref, std::nullopt, yes, [] {
      return Status(MakeError(ErrorCode::kRefused, "the controller runs in AUT"));
    });
    REQUIRE_FALSE(w.outcome.ok());
    CHECK(robot.writes == 0);
    CHECK(asked == 0);
    CHECK_FALSE(w.cancelled);
    REQUIRE(b->Close().ok());
    bool audited = false;
    for (const auto& e : AuditOf(path_b))
      audited |=
          e.what.find("robot write refused: the controller runs in AUT") != std::string::npos;
    CHECK(audited);
  }
  SECTION("the operator cancelling in the confirmation writes nothing") {
    const auto ref = b->state().DefaultExport()->ref;
    auto w = b->WriteToRobot(robot, path_b, ref, std::nullopt,
                             [](const robot_export::WritePreview&) { return false; }, {});
    REQUIRE_FALSE(w.outcome.ok());
    CHECK(w.cancelled);
    CHECK(robot.writes == 0);
  }
  SECTION("this session's frame is written, read back and the export step completed") {
    const auto candidate = *b->state().DefaultExport();
    auto w = b->WriteToRobot(robot, path_b, candidate.ref, std::nullopt, yes, {});
    REQUIRE(w.outcome.ok());
    CHECK(asked == 1);
    CHECK(robot.writes == 1);
    CHECK(w.base_index == candidate.base_index);
    CHECK(w.session_note.empty());
    REQUIRE(b->Close().ok());
    auto reader = session::SessionReader::Open(path_b);
    REQUIRE(reader.ok());
    auto events = (*reader)->StepEvents();
    REQUIRE(events.ok());
    REQUIRE_FALSE(events->empty());
    CHECK(events->back().step == session::Step::kExport);
    CHECK(events->back().completed);
  }
  b.reset();
  std::remove(path_a.c_str());
  std::remove(path_b.c_str());
}

TEST_CASE("A resumed session keeps its steps and its operator, and the resume is audited") {
  sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  const std::string path = TempSession("resume");
  {
    auto s = MeasuredSession(path, cell);
    REQUIRE(s->Close().ok());
  }
  auto r = OpenSession::Resume(path, cfg, "9.9-test");
  REQUIRE(r.ok());
  CHECK((*r)->who() == "open test");
  REQUIRE((*r)->restored() != nullptr);
  CHECK((*r)->state().position().has_value());
  CHECK_FALSE((*r)->state().base_runs().empty());
  REQUIRE((*r)->Close().ok());
  bool audited = false;
  for (const auto& e : AuditOf(path)) audited |= e.what == "session resumed in drillcal 9.9-test";
  CHECK(audited);
  CHECK_FALSE(OpenSession::Resume("/tmp/drillcal_open_no_such_file.drillcal", cfg, "x").ok());
  std::remove(path.c_str());
}

TEST_CASE("A session is finished only when complete, then its file is closed and whole") {
  sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  const std::string path = TempSession("finish"), other = TempSession("finish_other");
  auto s = MeasuredSession(path, cell);
  // Before its export: refused, the session stays open and usable.
  auto early = s->Finish(path);
  REQUIRE_FALSE(early.ok());
  CHECK(early.error().code == ErrorCode::kRefused);
  CHECK(early.error().message.find("saved to a file or written to the robot (step 5)") !=
        std::string::npos);
  // Another session's path (what a stale screen might send): refused.
  REQUIRE(s->RecordExportSaved("/tmp/x.src", "kuka", path).ok());
  auto wrong = s->Finish(other);
  REQUIRE_FALSE(wrong.ok());
  CHECK(wrong.error().message.find("is not the open session") != std::string::npos);
  CHECK(std::filesystem::exists(path + "-wal"));  // still open for writing
  // Complete: audited, closed, the journal folded back into the file.
  REQUIRE(s->Finish(path).ok());
  CHECK(s->path() == path);
  CHECK_FALSE(std::filesystem::exists(path + "-wal"));
  auto again = s->Finish(path);
  REQUIRE_FALSE(again.ok());
  CHECK(again.error().message == "The session is already finished.");
  int finished = 0;
  for (const auto& e : AuditOf(path))
    if (e.what == "session finished") {
      ++finished;
      CHECK(e.who == "open test");
    }
  CHECK(finished == 1);
  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  auto resume = (*reader)->Resume();
  REQUIRE(resume.ok());
  CHECK(resume->complete);
  s.reset();
  std::remove(path.c_str());
}
