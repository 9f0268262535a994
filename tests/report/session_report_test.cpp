// The session report (report/, drillcal-cli report): the PDF of a virtual-cell session whose frame
// was written to a (fake) controller and read back, with an engineer's override in its audit log,
// is read back with poppler's pdftotext and its text checked against the session file: cell,
// workpiece, operator, each step's verdict, every stored frame and its uncertainty, the laser
// numbers, the value written and read back, every audit entry, the file's SHA-256 (from
// sha256sum) and "Page i of N" on every page. A damaged, foreign or missing session is refused
// with a message naming the file and leaves no report file (and an existing one untouched).
#include "report/session_report.h"

#include "core/export/plausibility_gate.h"
#include "core/session/session_audit_sink.h"
#include "core/session/session_reader.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/open_session.h"
#include "core/workflow/sim_cell_io.h"
#include "tests/app/run_process.h"

#include "report/report_content.h"
#include <QByteArray>
#include <QGuiApplication>
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace drillcal;
using namespace drillcal::workflow;
using drillcal::testing::ReadAll;
using drillcal::testing::RunProgram;

namespace {

const std::string kOperator = "A. Meyer";
const std::string kEngineer = "B. Ingenieur";
const std::string kWorkpiece = "WING-L-0042 rev B";

std::string TempPath(const std::string& name) {
  return "/tmp/drillcal_report_" + std::to_string(::getpid()) + "_" + name;
}

QGuiApplication& App() {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "test";
  static char* argv[] = {name, nullptr};
  static QGuiApplication app(argc, argv);
  return app;
}

// A controller that stores what it is sent as REAL (32-bit), as a KRC does.
struct FakeController : robot_export::FrameWriter {
  XyzAbc stored;
  std::string Describe() const override { return "fake KRC 10.0.0.7:7000"; }
  Result<XyzAbc> WriteBase(int, const XyzAbc& base, const std::string&) override {
    auto f = [](double v) { return static_cast<double>(static_cast<float>(v)); };
    stored = XyzAbc{f(base.x), f(base.y), f(base.z), f(base.a), f(base.b), f(base.c)};
    return stored;
  }
  Result<XyzAbc> ReadBase(int) override { return stored; }
};

// One virtual-cell session, every step run, the default frame written to the controller and read
// back, and an engineer's override of the export gate: made once for the whole program.
const std::string& SessionFile() {
  static const std::string path = [] {
    const std::string p = TempPath("session.drillcal");
    std::remove(p.c_str());
    sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
    vc.noise.seed = 23;
    sim::VirtualCell cell(vc);
    SimCellIo io(cell);
    const CellConfig cfg = CellConfigForVirtualCell(cell);
    NewSession request;
    request.cell = cfg.cell_name;
    request.workpiece = kWorkpiece;
    request.operator_name = kOperator;
    auto s = OpenSession::Create(p, request, cfg);
    REQUIRE(s.ok());
    auto run = (*s)->runner().RunAll(io);
    if (!run) FAIL(run.error().message);
    const auto candidate = (*s)->state().DefaultExport();
    REQUIRE(candidate.has_value());
    // The export gate with tighter limits than the part's shift: passed by an engineer's override.
    {
      session::SessionAuditSink audit((*s)->writer());
      robot_export::PlausibilityLimits tight;
      tight.max_translation_mm = 5;
      REQUIRE(robot_export::ApplyPlausibilityGate(
                  candidate->actual_from_nominal, tight,
                  robot_export::Override{kEngineer, "part clamped 20 mm off on purpose"}, &audit,
                  "export kuka", kEngineer)
                  .ok());
    }
    FakeController robot;
    auto w = (*s)->WriteToRobot(robot, p, candidate->ref, std::nullopt,
                                [](const robot_export::WritePreview&) { return true; }, {});
    if (!w.outcome.ok()) FAIL(w.outcome.error().message);
    REQUIRE((*s)->Close().ok());
    return p;
  }();
  return path;
}

struct Cleanup {
  ~Cleanup() {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/tmp", ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("drillcal_report_" + std::to_string(::getpid()) + "_", 0) == 0)
        std::filesystem::remove(e.path(), ec);
    }
  }
} cleanup;

// poppler-utils' program `name` (found by CMake); the test fails when it is missing.
std::string Poppler(const char* found, const char* name) {
  const std::string path = found;
  if (path.empty() || path.find("NOTFOUND") != std::string::npos) {
    FAIL(std::string(name) + " is missing: install poppler-utils (scripts/bootstrap.sh)");
  }
  return path;
}

testing::ProcessResult RunAt(const std::string& exe, const std::vector<std::string>& args) {
  const std::filesystem::path p(exe);
  return RunProgram(p.filename().string(), args, p.parent_path().string());
}

std::string PdfText(const std::string& pdf) {
  const std::string txt = pdf + ".txt";
  auto r = RunAt(Poppler(DRILLCAL_PDFTOTEXT, "pdftotext"), {"-layout", pdf, txt});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return ReadAll(txt);
}

int PdfPages(const std::string& pdf) {
  auto r = RunAt(Poppler(DRILLCAL_PDFINFO, "pdfinfo"), {pdf});
  REQUIRE(r.exit_code == 0);
  const auto at = r.out.find("Pages:");
  REQUIRE(at != std::string::npos);
  return std::stoi(r.out.substr(at + 6));
}

// The text with every run of spaces made one space (a table cell's columns are spaced out).
std::string OneSpace(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == ' ' && !out.empty() && out.back() == ' ') continue;
    out += c;
  }
  return out;
}

bool Has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

// The line of `text` that starts (after blanks) with `start`.
std::string LineStarting(const std::string& text, const std::string& start) {
  size_t pos = 0;
  while (pos < text.size()) {
    const size_t end = std::min(text.find('\n', pos), text.size());
    std::string line = text.substr(pos, end - pos);
    const size_t first = line.find_first_not_of(' ');
    if (first != std::string::npos && line.compare(first, start.size(), start) == 0) return line;
    pos = end + 1;
  }
  return "";
}

}  // namespace

TEST_CASE("the PDF of a virtual-cell session holds the session's numbers") {
  App();
  const std::string pdf = TempPath("report.pdf");
  auto written = report::WriteSessionReport(SessionFile(), pdf);
  if (!written) FAIL(written.error().message);
  const std::string text = PdfText(pdf);
  const std::string flat = OneSpace(text);
  auto contents = session::SessionReader::ReadAll(SessionFile());
  REQUIRE(contents.ok());
  const auto& m = contents->session.metadata;

  SECTION("who, what and where") {
    CHECK(Has(text, m.cell));
    CHECK(Has(text, kWorkpiece));
    CHECK(Has(text, kOperator));
    CHECK(Has(text, contents->session.uuid));
    CHECK(Has(text, m.software_version));
  }
  SECTION("the SHA-256 of the session file, as sha256sum computes it") {
    auto r = RunProgram("sha256sum", {SessionFile()}, "/usr/bin");
    REQUIRE(r.exit_code == 0);
    const std::string sha = r.out.substr(0, 64);
    CHECK(written->sha256 == sha);
    CHECK(Has(text, sha));
  }
  SECTION("every page says Page i of N") {
    const int pages = PdfPages(pdf);
    CHECK(pages == written->pages);
    CHECK(pages >= 3);
    for (int i = 1; i <= pages; ++i) {
      INFO("page " << i);
      CHECK(Has(text, "Page " + std::to_string(i) + " of " + std::to_string(pages)));
    }
    CHECK_FALSE(Has(text, "Page " + std::to_string(pages + 1) + " of"));
  }
  SECTION("each step with its status and the verdict of its newest result") {
    for (session::Step st : session::AllSteps()) {
      const session::StepInfo& info = session::InfoOf(st);
      const std::string line =
          OneSpace(LineStarting(text, std::to_string(info.operator_step) + ". " + info.title));
      INFO(info.title << ": " << line);
      REQUIRE_FALSE(line.empty());
      const session::ResultRecord* latest = nullptr;
      for (const auto& r : contents->results) {
        if (r.step == st) latest = &r;
      }
      CHECK(Has(line, " completed "));
      if (latest) CHECK(Has(line, std::string(" ") + VerdictName(latest->verdict) + " "));
    }
  }
  SECTION("every base-detection frame with its uncertainty, as stored") {
    int runs = 0;
    for (const auto& r : contents->results) {
      if (r.step != session::Step::kBaseDetection) continue;
      ++runs;
      const auto& f = r.summary.at("actual_from_nominal").at("xyzabc");
      const std::string values =
          "value " + report::Mm(f.at("x").get<double>()) + " " +
          report::Mm(f.at("y").get<double>()) + " " + report::Mm(f.at("z").get<double>()) + " " +
          report::Deg(f.at("a").get<double>()) + " " + report::Deg(f.at("b").get<double>()) + " " +
          report::Deg(f.at("c").get<double>());
      INFO("result " << r.id << ": " << values);
      CHECK(Has(flat, values));
      CHECK(Has(flat, "Base detection: result " + std::to_string(r.id) + " (" + r.method + ")"));
      CHECK(Has(flat, std::string("verdict: ") + VerdictName(r.verdict)));
      // Its 1-sigma row: the square root of the covariance's diagonal.
      const auto& cov = r.summary.at("covariance");
      const double sx = std::sqrt(cov.at(0).at(0).get<double>());
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.*f", sx >= 0.1 ? 2 : sx >= 0.01 ? 3 : 4, sx);
      CHECK(Has(flat, std::string("1σ ") + buf + " "));
      for (const auto& reason : r.reasons) CHECK(Has(flat, reason.substr(0, 40)));
    }
    CHECK(runs >= 2);
  }
  SECTION("the calibration numbers with their uncertainties") {
    for (const auto& r : contents->results) {
      if (r.step == session::Step::kLaserCalibration) {
        CHECK(Has(flat, "laser beam angle " + report::Deg(r.summary.at("beam_angle_deg")) + " "));
      }
      if (r.step == session::Step::kLaserZeroing) {
        CHECK(Has(flat, "laser zero s_z0 (mean) " + report::Mm(r.summary.at("s_z0_mm")) + " "));
      }
      if (r.step == session::Step::kPositionCalibration) {
        const double px = r.summary.at("scale").at("px_per_mm");
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", px);
        CHECK(Has(flat, std::string("pixel scale ") + buf + " "));
      }
    }
    CHECK(Has(text, "Calibration in use"));
    CHECK(Has(flat, "from this session (" + contents->session.uuid + ")"));
  }
  SECTION("the frame written to the robot and what it read back") {
    int writes = 0;
    for (const auto& a : contents->audit) {
      if (!a.details.is_object() || !a.details.contains("read_back")) continue;
      ++writes;
      for (const auto& [key, row] : {std::pair<const char*, const char*>{"written", "written"},
                                     {"read_back", "read back"}}) {
        const auto& v = a.details.at(key);
        const std::string frame = std::string(row) + " " + report::Mm(v.at(0)) + " " +
                                  report::Mm(v.at(1)) + " " + report::Mm(v.at(2)) + " " +
                                  report::Deg(v.at(3)) + " " + report::Deg(v.at(4)) + " " +
                                  report::Deg(v.at(5));
        INFO(key << ": " << frame);
        CHECK(Has(flat, frame));
      }
    }
    CHECK(writes == 1);
    CHECK(Has(text, "fake KRC 10.0.0.7:7000"));
  }
  SECTION("every audit entry, the override marked") {
    for (const auto& a : contents->audit) {
      INFO(a.what);
      CHECK(Has(flat, a.at_utc));
      CHECK(Has(flat, a.what.substr(0, std::min<size_t>(a.what.size(), 24))));
    }
    CHECK(Has(flat, "OVERRIDE: plausibility override"));
    CHECK(Has(text, kEngineer));
    CHECK(Has(flat, "1 override(s)"));
  }
}

TEST_CASE("drillcal-cli report writes the PDF and reads the session only") {
  const std::string pdf = TempPath("cli.pdf");
  const auto before = ReadAll(SessionFile());
  auto r = RunProgram("drillcal-cli", {"report", SessionFile(), "--out", pdf});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(Has(r.out, "wrote " + pdf));
  CHECK(ReadAll(SessionFile()) == before);
  CHECK_FALSE(std::filesystem::exists(SessionFile() + "-wal"));
  CHECK(Has(PdfText(pdf), kOperator));
}

TEST_CASE("drillcal-cli report --language de writes the same numbers in German") {
  const std::string en = TempPath("en.pdf"), de = TempPath("de.pdf");
  auto r = RunProgram("drillcal-cli", {"report", SessionFile(), "--out", en});
  REQUIRE(r.exit_code == 0);
  auto g = RunProgram("drillcal-cli", {"report", SessionFile(), "--out", de, "--language", "de"});
  INFO(g.err);
  REQUIRE(g.exit_code == 0);
  const std::string en_text = PdfText(en), de_text = PdfText(de);
  // The report's own words in German (docs/TRANSLATION.md) ...
  for (const char* word : {"drillcal-Sitzungsbericht", "Verwendete Kalibrierung", "Schritte",
                           "Prüfprotokoll", "Seite 1 von", "Bezugsbohrungen", "Werkstück"}) {
    INFO(word);
    CHECK(Has(de_text, word));
  }
  for (const char* word : {"Calibration in use", "Audit log", "Page 1 of"}) {
    INFO(word);
    CHECK_FALSE(Has(de_text, word));
  }
  // ... and the same session: the SHA-256, the names and the frame's numbers as in English.
  auto contents = session::SessionReader::ReadAll(SessionFile());
  REQUIRE(contents.ok());
  CHECK(Has(de_text, contents->session.uuid));
  CHECK(Has(de_text, kOperator));
  CHECK(Has(de_text, g.out.substr(g.out.find("SHA-256 ") + 8, 64)));
  const std::string en_frame = OneSpace(LineStarting(en_text, "value"));
  const std::string de_frame = OneSpace(LineStarting(de_text, "Wert"));
  REQUIRE_FALSE(en_frame.empty());
  CHECK(en_frame.substr(en_frame.find("value") + 5) == de_frame.substr(de_frame.find("Wert") + 4));
  CHECK(PdfPages(de) == PdfPages(en));

  auto bad = RunProgram("drillcal-cli",
                        {"report", SessionFile(), "--out", TempPath("xx.pdf"), "--language", "xx"});
  CHECK(bad.exit_code == 2);
  CHECK(Has(bad.err, "unknown language \"xx\""));
  CHECK_FALSE(std::filesystem::exists(TempPath("xx.pdf")));
}

TEST_CASE("a damaged, foreign or missing session gives a clear error and no file") {
  App();
  const std::string good = ReadAll(SessionFile());
  REQUIRE(good.size() > 8192);
  struct Case {
    const char* what;
    std::string bytes;
    bool create = true;
  };
  std::string garbage = good;
  for (size_t i = 4096; i < garbage.size(); i += 7) garbage[i] = static_cast<char>(i * 31);
  const std::vector<Case> cases = {
      {"truncated", good.substr(0, good.size() / 3)},
      {"garbage", garbage},
      {"text", "this is not a session file\n"},
      {"empty", ""},
      {"missing", "", false},
  };
  for (const auto& c : cases) {
    DYNAMIC_SECTION(c.what) {
      const std::string bad = TempPath(std::string(c.what) + ".drillcal");
      std::remove(bad.c_str());
      if (c.create) std::ofstream(bad, std::ios::binary) << c.bytes;
      const std::string pdf = TempPath(std::string(c.what) + ".pdf");
      std::remove(pdf.c_str());
      auto w = report::WriteSessionReport(bad, pdf);
      REQUIRE_FALSE(w.ok());
      INFO(w.error().message);
      CHECK(Has(w.error().message, bad));
      CHECK_FALSE(std::filesystem::exists(pdf));
      // An existing report is left as it was.
      std::ofstream(pdf) << "old report";
      auto r = RunProgram("drillcal-cli", {"report", bad, "--out", pdf});
      CHECK(r.exit_code == 2);
      CHECK(Has(r.err, bad));
      CHECK(testing::CountLines(r.err) == 1);
      CHECK(ReadAll(pdf) == "old report");
      // No temporary file is left beside it.
      int left = 0;
      for (const auto& e : std::filesystem::directory_iterator("/tmp")) {
        left += e.path().filename().string().rfind(std::filesystem::path(pdf).filename().string(),
                                                   0) == 0 &&
                e.path() != std::filesystem::path(pdf);
      }
      CHECK(left == 0);
    }
  }
}

TEST_CASE("a folder that cannot be written is an error naming the report file") {
  App();
  const std::string pdf = "/nonexistent-folder-drillcal/report.pdf";
  auto w = report::WriteSessionReport(SessionFile(), pdf);
  REQUIRE_FALSE(w.ok());
  CHECK(Has(w.error().message, pdf));
  CHECK_FALSE(std::filesystem::exists(pdf));
}
