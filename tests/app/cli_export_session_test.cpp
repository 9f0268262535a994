// drillcal-cli export --session exports what the GUI writes: the corrected base C * BASE_nominal
// with the session's nominal base and base index; the correction C only with --frame,
// --correction-only or a session without a nominal base; every text says which it is.
#include "core/codec/json_codec.h"
#include "core/export/frame_export.h"
#include "core/session/session_writer.h"
#include "core/workflow/cell_config.h"
#include "tests/app/run_process.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <string>

namespace drillcal::robot_export {
namespace {

using testing::RunProgram;

const Rigid3 kC = RigidFromXyzAbc(XyzAbc{1.2, -0.8, 0.5, 0.3, -0.1, 0.05});
const XyzAbc kNominalBase{1650.0, 250.0, 520.0, 0.0, 180.0, 0.0};

// A session as the GUI / simulate --save stores it: the cell configuration in device_config.
std::string MakeSession(bool with_cell_config) {
  const std::string path = testing::TempFile("", ".drillcal");
  std::filesystem::remove(path);
  session::SessionMetadata meta;
  if (with_cell_config) {
    workflow::CellConfig cfg;
    cfg.nominal_base = kNominalBase;
    cfg.base_index = 3;
    meta.device_config = {{"cell_config", workflow::CellConfigToJson(cfg)}, {"robot", "KUKA"}};
  }
  auto w = session::SessionWriter::Create(path, meta);
  REQUIRE(w.ok());
  BaseDetectionSummary s;
  s.actual_from_nominal = kC;
  REQUIRE((*w)->AddResult(session::Step::kBaseDetection, "lsq", {}, codec::ToJson(s), Acceptance{})
              .ok());
  return path;
}

std::string BaseDataLine(const std::string& krl) {
  std::smatch m;
  REQUIRE(std::regex_search(krl, m, std::regex("\nBASE_DATA\\[[0-9]+\\]=\\{[^}]*\\}")));
  return m[0].str();
}

TEST_CASE("export --session exports C * BASE_nominal of the session, as the GUI does",
          "[cli][export]") {
  const std::string path = MakeSession(true);
  const Rigid3 corrected = kC * RigidFromXyzAbc(kNominalBase);
  for (const char* f : {"kuka", "abb", "fanuc", "json", "csv"}) {
    INFO(f);
    const auto r = RunProgram("drillcal-cli", {"export", "--format", f, "--session", path});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    auto p = ParseExport(*ParseExportFormat(f), r.out);
    REQUIRE(p.ok());
    CHECK(CompareFrames(p->frame, corrected).translation_mm < 1e-6);
    CHECK(CompareFrames(p->frame, corrected).rotation_deg < 1e-6);
    REQUIRE(p->nominal_base.has_value());
    CHECK(CompareFrames(*p->nominal_base, RigidFromXyzAbc(kNominalBase)).translation_mm < 1e-6);
    if (std::string(f) != "abb") CHECK(p->base_index == 3);  // the cell's base, not 1
    if (std::string(f) != "fanuc" && std::string(f) != "json")
      CHECK(r.out.find("corrected base = C * BASE_nominal") != std::string::npos);
    CHECK(r.out.find("not a base") == std::string::npos);
  }
  // The GUI's export page: nominal base and base index from the session's cell configuration.
  ExportRequest gui;
  gui.actual_from_nominal = kC;
  gui.nominal_base = RigidFromXyzAbc(kNominalBase);
  gui.base_index = 3;
  const auto cli = RunProgram("drillcal-cli", {"export", "--format", "kuka", "--session", path});
  CHECK(BaseDataLine(cli.out) == BaseDataLine(WriteExport(ExportFormat::kKuka, gui).value()));
  CHECK(cli.out.find("BASE_nominal from the session's cell configuration") != std::string::npos);

  // --base-index and --corrected-base still choose; --correction-only exports C itself.
  const auto other =
      RunProgram("drillcal-cli", {"export", "--format", "kuka", "--session", path, "--base-index",
                                  "5", "--corrected-base", "1000,0,0,0,0,0"});
  REQUIRE(other.exit_code == 0);
  auto po = ParseExport(ExportFormat::kKuka, other.out);
  REQUIRE(po.ok());
  CHECK(po->base_index == 5);
  CHECK(CompareFrames(po->frame, kC * RigidFromXyzAbc(XyzAbc{1000, 0, 0, 0, 0, 0})).translation_mm <
        1e-6);
  const auto only = RunProgram(
      "drillcal-cli", {"export", "--format", "kuka", "--session", path, "--correction-only"});
  REQUIRE(only.exit_code == 0);
  auto pc = ParseExport(ExportFormat::kKuka, only.out);
  REQUIRE(pc.ok());
  CHECK(CompareFrames(pc->frame, kC).translation_mm < 1e-9);
  CHECK_FALSE(pc->nominal_base.has_value());
  CHECK(only.out.find("correction C = actual_from_nominal (not a base") != std::string::npos);
  CHECK(only.out.find(";FOLD drillcal: corrected base") == std::string::npos);
  const auto both =
      RunProgram("drillcal-cli", {"export", "--format", "kuka", "--session", path,
                                  "--correction-only", "--corrected-base", "1,2,3,0,0,0"});
  CHECK(both.exit_code == 2);
  CHECK(both.err.find("exclude each other") != std::string::npos);
  std::filesystem::remove(path);
}

TEST_CASE("export of a correction says it is not a base", "[cli][export]") {
  const std::string path = MakeSession(false);  // no cell configuration stored
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"export", "--format", "kuka", "--session", path},
        std::vector<std::string>{"export", "--format", "kuka", "--frame",
                                 "1.2,-0.8,0.5,0.3,-0.1,0.05"}}) {
    INFO(args[3]);
    const auto r = RunProgram("drillcal-cli", args);
    REQUIRE(r.exit_code == 0);
    auto p = ParseExport(ExportFormat::kKuka, r.out);
    REQUIRE(p.ok());
    CHECK(CompareFrames(p->frame, kC).translation_mm < 1e-6);
    CHECK_FALSE(p->nominal_base.has_value());
    CHECK(p->base_index == 1);
    CHECK(r.out.find("; BASE_DATA[1] below: correction C = actual_from_nominal (not a base") !=
          std::string::npos);
    CHECK(r.out.find("corrected base =") == std::string::npos);
  }
  for (const char* f : {"abb", "csv"}) {
    const auto r = RunProgram("drillcal-cli", {"export", "--format", f, "--session", path});
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("correction C = actual_from_nominal (not a base") != std::string::npos);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace drillcal::robot_export
