// Exports for quality systems (core/quality, drillcal-cli export-quality): the per-hole CSV of a
// virtual-cell session carries the numbers of its stored results and parses back through
// core/io/csv; the session result JSON validates against docs/session-result.schema.json (and a
// document without a required key does not); a damaged or foreign file is refused with exit 2 and
// no output file.
#include "core/quality/quality_export.h"

#include "core/io/csv.h"
#include "core/session/session_reader.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/open_session.h"
#include "core/workflow/session_restore.h"
#include "core/workflow/sim_cell_io.h"
#include "tests/app/run_process.h"
#include "tests/app/test_users.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

const std::string kWorkpiece = "WING-L \"0042\", rev B";

std::string TempPath(const std::string& name) {
  return "/tmp/drillcal_quality_" + std::to_string(::getpid()) + "_" + name;
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

HoleList& NominalDatumHoles() {
  static HoleList holes;
  return holes;
}

// One finished virtual-cell session, made once for the whole test program.
const std::string& SessionFile() {
  static const std::string path = [] {
    const std::string p = TempPath("session.drillcal");
    std::remove(p.c_str());
    sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
    vc.noise.seed = 17;
    sim::VirtualCell cell(vc);
    SimCellIo io(cell);
    CellConfig cfg = CellConfigForVirtualCell(cell);
    NominalDatumHoles() = cfg.datum_holes;
    NewSession request;
    request.cell = cfg.cell_name;
    request.workpiece = kWorkpiece;
    request.operator_name = "A. Meyer";
    auto s = OpenSession::Create(p, request, cfg);
    REQUIRE(s.ok());
    REQUIRE((*s)->runner().RunAll(io).ok());
    return p;
  }();
  return path;
}

struct Cleanup {
  ~Cleanup() { std::remove(TempPath("session.drillcal").c_str()); }
} cleanup;

double Num(const CsvTable& t, const CsvTable::Row& r, const char* column) {
  const int c = t.Column(column);
  REQUIRE(c >= 0);
  auto v = ParseFiniteDouble(r.fields.at(static_cast<size_t>(c)));
  REQUIRE(v.has_value());
  return *v;
}

std::string Text(const CsvTable& t, const CsvTable::Row& r, const char* column) {
  const int c = t.Column(column);
  REQUIRE(c >= 0);
  return r.fields.at(static_cast<size_t>(c));
}

int Validate(const std::string& doc_path) {
  // Debian's interpreter, whose python3-jsonschema scripts/bootstrap.sh installs (a python3 earlier
  // on PATH may lack it).
  const char* python = ::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3 " : "python3 ";
  const std::string cmd = std::string(python) + DRILLCAL_SOURCE_DIR +
                          "/tests/app/validate_json_schema.py " + DRILLCAL_SOURCE_DIR +
                          "/docs/session-result.schema.json " + doc_path;
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("the quality CSV has one row per hole of every stored run with the stored numbers") {
  const std::string& file = SessionFile();
  auto reader = session::SessionReader::Open(file);
  REQUIRE(reader.ok());
  auto restored = RestoreSession(**reader);
  REQUIRE(restored.ok());
  REQUIRE(restored->base.has_value());

  auto csv = quality::QualityCsvOfFile(SessionFile());
  REQUIRE(csv.ok());
  auto table = ParseCsv(*csv, "quality.csv");
  REQUIRE(table.ok());
  CHECK(table->header == quality::QualityCsvColumns());

  std::map<std::string, Eigen::Vector3d> nominal;
  for (const auto& h : NominalDatumHoles()) nominal[h.id] = h.p_mm;
  std::map<std::string, Eigen::Vector3d> measured;
  for (const auto& h : restored->holes) measured[h.id] = h.p_base;

  REQUIRE_FALSE(restored->base_result_ids.empty());
  for (const auto& [method, result_id] : restored->base_result_ids) {
    INFO("method " << BaseMethodName(method) << ", result " << result_id);
    const BaseDetectionSummary& s = restored->base->frames.at(method);
    std::vector<const CsvTable::Row*> rows;
    for (const auto& r : table->rows) {
      if (Text(*table, r, "result_id") == std::to_string(result_id)) rows.push_back(&r);
    }
    const size_t holes = s.residuals.size() + s.check_residuals.size() +
                         s.excluded_residuals.size() + s.target_errors.size();
    REQUIRE(rows.size() == holes);
    REQUIRE(holes > 3);
    auto check_hole = [&](const HoleResidual& h, const char* kind) {
      const CsvTable::Row* row = nullptr;
      for (const auto* r : rows) {
        if (Text(*table, *r, "hole") == h.id) row = r;
      }
      REQUIRE(row != nullptr);
      CHECK(Text(*table, *row, "hole_kind") == kind);
      CHECK(Text(*table, *row, "method") == BaseMethodName(method));
      CHECK(Text(*table, *row, "workpiece") == kWorkpiece);
      CHECK(Text(*table, *row, "operator") == "A. Meyer");
      CHECK(Text(*table, *row, "session_uuid") == restored->session.uuid);
      // Full precision: the residual and the nominal read back bit for bit.
      CHECK(Num(*table, *row, "residual_x_mm") == h.d_mm.x());
      CHECK(Num(*table, *row, "residual_y_mm") == h.d_mm.y());
      CHECK(Num(*table, *row, "residual_z_mm") == h.d_mm.z());
      CHECK(Num(*table, *row, "residual_mm") == h.norm_mm);
      CHECK(Num(*table, *row, "nominal_x_mm") == nominal.at(h.id).x());
      CHECK(Num(*table, *row, "nominal_z_mm") == nominal.at(h.id).z());
      // measured = C * nominal + residual: the hole the run was solved with.
      const Eigen::Vector3d m(Num(*table, *row, "measured_x_mm"),
                              Num(*table, *row, "measured_y_mm"),
                              Num(*table, *row, "measured_z_mm"));
      CHECK((m - measured.at(h.id)).norm() < 1e-9);
      CHECK(Num(*table, *row, "sigma_x_mm") > 0);
      CHECK(Text(*table, *row, "uncertainty_source") == "measured_hole");
      CHECK_FALSE(Text(*table, *row, "calibration_id").empty());
    };
    for (const auto& h : s.residuals) check_hole(h, "fit");
    for (const auto& h : s.check_residuals) check_hole(h, "check");
    for (size_t i = 0; i < s.target_errors.size(); ++i) {
      const std::string id = "program hole " + std::to_string(i + 1);
      const CsvTable::Row* row = nullptr;
      for (const auto* r : rows) {
        if (Text(*table, *r, "hole") == id) row = r;
      }
      REQUIRE(row != nullptr);
      CHECK(Text(*table, *row, "hole_kind") == "program");
      CHECK(Num(*table, *row, "nominal_x_mm") == s.target_errors[i].p_nominal_mm.x());
      CHECK(Num(*table, *row, "sigma_y_mm") == s.target_errors[i].sigma_xyz_mm.y());
      CHECK(Num(*table, *row, "radius95_mm") == s.target_errors[i].radius95_mm);
      CHECK(Text(*table, *row, "residual_x_mm").empty());
      CHECK(Text(*table, *row, "uncertainty_source") == "predicted_error");
    }
  }
}

TEST_CASE("the quality CSV round-trips through the CSV parser with RFC 4180 quoting") {
  auto csv = quality::QualityCsvOfFile(SessionFile());
  REQUIRE(csv.ok());
  // The workpiece holds a comma and quotes: quoted, quotes doubled.
  CHECK(csv->find("\"WING-L \"\"0042\"\", rev B\"") != std::string::npos);
  CHECK(csv->find("\r\n") != std::string::npos);
  auto table = ParseCsv(*csv, "quality.csv");
  REQUIRE(table.ok());
  REQUIRE_FALSE(table->rows.empty());
  for (const auto& r : table->rows) {
    REQUIRE(r.fields.size() == table->header.size());
    CHECK(r.fields[static_cast<size_t>(table->Column("workpiece"))] == kWorkpiece);
  }
  // Through the CLI: the same text in the file.
  const std::string out = TempPath("cli.csv");
  auto run = testing::RunProgram("drillcal-cli", {"export-quality", SessionFile(), "--csv", out});
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  CHECK(testing::ReadAll(out) == *csv);
  std::remove(out.c_str());
}

TEST_CASE("the session result JSON validates against docs/session-result.schema.json") {
  auto doc = quality::SessionResultJsonOfFile(SessionFile());
  REQUIRE(doc.ok());
  CHECK((*doc)["format"] == "drillcal-session-result");
  CHECK((*doc)["format_version"] == 1);
  REQUIRE((*doc)["base_detection_runs"].size() >= 3);
  CHECK((*doc)["session"]["workpiece"] == kWorkpiece);

  const std::string path = TempPath("result.json");
  auto run = testing::RunProgram("drillcal-cli", {"export-quality", SessionFile(), "--json", path});
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  CHECK(nlohmann::json::parse(testing::ReadAll(path)) == *doc);
  CHECK(Validate(path) == 0);

  SECTION("a document without a required key is rejected") {
    nlohmann::json bad = *doc;
    bad["session"].erase("uuid");
    WriteText(path, bad.dump());
    CHECK(Validate(path) == 1);
  }
  SECTION("a document of another format version is rejected") {
    nlohmann::json bad = *doc;
    bad["format_version"] = 2;
    WriteText(path, bad.dump());
    CHECK(Validate(path) == 1);
  }
  SECTION("a hole without its residual is rejected") {
    nlohmann::json bad = *doc;
    bad["base_detection_runs"][0]["holes"][0].erase("residual_mm");
    WriteText(path, bad.dump());
    CHECK(Validate(path) == 1);
  }
  std::remove(path.c_str());
}

TEST_CASE("export-quality refuses a damaged or foreign file with exit 2 and writes nothing") {
  const std::string csv = TempPath("refused.csv"), json = TempPath("refused.json");
  std::remove(csv.c_str());
  std::remove(json.c_str());

  SECTION("a text file") {
    const std::string foreign = TempPath("foreign.drillcal");
    WriteText(foreign, "hole,x,y,z\nP1,1,2,3\n");
    auto run = testing::RunProgram("drillcal-cli",
                                   {"export-quality", foreign, "--csv", csv, "--json", json});
    CHECK(run.exit_code == 2);
    CHECK(testing::CountLines(run.err) == 1);
    std::remove(foreign.c_str());
  }
  SECTION("a session file with overwritten pages") {
    const std::string damaged = TempPath("pages.drillcal");
    std::string bytes = testing::ReadAll(SessionFile());
    for (size_t at = 8192; at + 200 < bytes.size(); at += 4096) {
      bytes.replace(at + 100, 100, std::string(100, '\xff'));
    }
    WriteText(damaged, bytes);
    auto run = testing::RunProgram("drillcal-cli",
                                   {"export-quality", damaged, "--csv", csv, "--json", json});
    CHECK(run.exit_code == 2);
    CHECK(testing::CountLines(run.err) == 1);
    std::remove(damaged.c_str());
  }
  SECTION("a truncated session file") {
    const std::string damaged = TempPath("damaged.drillcal");
    const std::string bytes = testing::ReadAll(SessionFile());
    WriteText(damaged, bytes.substr(0, bytes.size() / 3));
    auto run = testing::RunProgram("drillcal-cli",
                                   {"export-quality", damaged, "--csv", csv, "--json", json});
    CHECK(run.exit_code == 2);
    CHECK_FALSE(run.err.empty());
    std::remove(damaged.c_str());
  }
  SECTION("a missing file leaves an existing output as it was") {
    WriteText(csv, "keep me\n");
    auto run = testing::RunProgram("drillcal-cli",
                                   {"export-quality", TempPath("missing.drillcal"), "--csv", csv});
    CHECK(run.exit_code == 2);
    CHECK(testing::ReadAll(csv) == "keep me\n");
    std::remove(csv.c_str());
  }
  SECTION("neither --csv nor --json is bad input") {
    auto run = testing::RunProgram("drillcal-cli", {"export-quality", SessionFile()});
    CHECK(run.exit_code == 2);
  }
  CHECK_FALSE(std::filesystem::exists(csv));
  CHECK_FALSE(std::filesystem::exists(json));
  // No temporary file left beside the outputs.
  for (const auto& e : std::filesystem::directory_iterator("/tmp")) {
    CHECK(e.path().filename().string().find(".drillcal_quality_" + std::to_string(::getpid()) +
                                            "_refused") == std::string::npos);
  }
}

TEST_CASE("a re-solve stored in the session gets rows and a run of its own") {
  const std::string copy = TempPath("resolved.drillcal");
  std::filesystem::copy_file(SessionFile(), copy,
                             std::filesystem::copy_options::overwrite_existing);
  auto before = quality::SessionResultJsonOfFile(copy);
  REQUIRE(before.ok());
  const std::string users = TempPath("resolve_users.json");
  std::filesystem::remove(users);
  testing::MakeTestUsers(users);
  auto resolve =
      testing::RunProgramWithInput("drillcal-cli",
                                   {"session", "resolve", copy, "--method", "direct", "--engineer",
                                    testing::kTestEngineer, "--users", users},
                                   std::string(testing::kTestEngineerPassword) + "\n");
  INFO(resolve.err);
  REQUIRE((resolve.exit_code == 0 || resolve.exit_code == 1));
  auto after = quality::SessionResultJsonOfFile(copy);
  REQUIRE(after.ok());
  const auto& runs = (*after)["base_detection_runs"];
  REQUIRE(runs.size() == (*before)["base_detection_runs"].size() + 1);
  const auto& last = runs.back();
  CHECK(last["method"] == "direct");
  CHECK(last["created_by"] == "E. Engineer (engineer)");
  CHECK(last["derived_from"].is_number_integer());
  CHECK_FALSE(last["calibration_id"].is_null());
  CHECK_FALSE(last["holes"].empty());
  for (const auto& h : last["holes"]) CHECK(h["nominal_mm"].is_array());

  auto csv = quality::QualityCsvOfFile(copy);
  REQUIRE(csv.ok());
  auto table = ParseCsv(*csv, "quality.csv");
  REQUIRE(table.ok());
  size_t rows = 0;
  for (const auto& r : table->rows) {
    rows += Text(*table, r, "result_id") == std::to_string(last["result_id"].get<long long>());
  }
  CHECK(rows == last["holes"].size() + last["program_holes"].size());
  const std::string doc = TempPath("resolved.json");
  WriteText(doc, after->dump());
  CHECK(Validate(doc) == 0);
  std::remove(doc.c_str());
  std::remove(copy.c_str());
  std::remove(users.c_str());
  std::remove((users + ".lock").c_str());
}
