// drillcal-cli solve: compensation frame from nominal and measured hole CSV files.
#include "app/cli/cli_io.h"
#include "app/cli/cli_numbers.h"
#include "app/cli/command.h"
#include "core/basedetect/acceptance.h"
#include "core/basedetect/base_detection.h"
#include "core/codec/json_codec.h"
#include "core/io/hole_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <regex>

namespace drillcal::cli {
namespace {

struct SolveArgs {
  std::string method = "lsq";
  std::string nominal, measured, targets;
  double sigma_mm = 0;
  bool json = false;
  bool ceres = false;
  std::string loss = "none";
  double loss_scale_mm = 0.05;
};

// Names the file and line of the first quoted id in a solver message.
std::string Locate(const std::string& message, const HoleCsv& nominal, const HoleCsv& measured) {
  const bool about_nominal = message.rfind("nominal", 0) == 0;
  const HoleCsv& file = about_nominal ? nominal : measured;
  std::smatch m;
  if (std::regex_search(message, m, std::regex("'([^']+)'"))) {
    auto it = file.line_of_id.find(m[1].str());
    if (it != file.line_of_id.end())
      return file.source + ": line " + std::to_string(it->second) + ": " + message;
  }
  std::smatch list;
  if (std::regex_search(message, list, std::regex("hole\\(s\\) ([^ ]+)"))) {
    auto it = nominal.line_of_id.find(list[1].str().substr(0, list[1].str().find(',')));
    if (it != nominal.line_of_id.end())
      return nominal.source + ": line " + std::to_string(it->second) + ": " + message;
  }
  return file.source + ": " + message;
}

// How the per-hole uncertainty used for the covariance was obtained.
struct SigmaSource {
  double sigma_mm = 0;
  bool derived = false;
  std::string how;  // one sentence
};

// The per-axis standard uncertainty of one measured hole estimated from the data: a least-squares
// fit of the fit holes (their weights, no robust loss) leaves 3n - 6 degrees of freedom, so
// sigma = sqrt(sum |r_i|^2 / (3n - 6)). Derived only from at least four fit holes (6 or more
// degrees of freedom): the residuals of three holes show little more than the pattern's shape
// error. The residuals include the part's shape error, so the estimate is an upper bound of the
// measurement noise alone. nullopt when the holes cannot be fitted at all (the solve says why).
Result<std::optional<SigmaSource>> DeriveSigma(const HoleList& nominal, const HoleList& measured,
                                               const BaseDetectionOptions& o) {
  BaseDetectionOptions lsq = o;
  lsq.method = BaseMethod::kLeastSquares;
  lsq.ceres_refine = false;
  lsq.loss = RobustLoss::kNone;
  lsq.hole_sigma_mm = 0;
  lsq.targets_nominal.clear();
  auto fit = DetectBase(nominal, measured, lsq);
  std::size_t n = 0;  // fit holes
  if (fit) {
    n = fit->residuals.size();
  } else {
    for (const auto& h : nominal) {
      const bool seen = std::any_of(measured.begin(), measured.end(),
                                    [&](const Hole& m) { return m.id == h.id; });
      n += seen && h.role == HoleRole::kFit;
    }
  }
  const char* pass = "; pass --sigma MM (the per-axis uncertainty of a measured hole)";
  if (n < 4) {
    return MakeError(
        ErrorCode::kInvalidArgument,
        "--targets needs --sigma MM: the per-hole uncertainty can only be derived from "
        "the residuals of at least 4 fit holes, these files have " +
            std::to_string(n) + pass);
  }
  if (!fit) return std::optional<SigmaSource>();
  double ss = 0;
  for (const auto& r : fit->residuals) ss += r.norm_mm * r.norm_mm;
  const double dof = 3.0 * static_cast<double>(n) - 6.0;
  SigmaSource out;
  out.sigma_mm = std::sqrt(ss / dof);
  out.derived = true;
  if (!(out.sigma_mm > 0)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     std::string("--targets needs --sigma MM: the fit residuals are zero, so no "
                                 "uncertainty can be derived from them") +
                         pass);
  }
  char buf[300];
  std::snprintf(buf, sizeof(buf),
                "hole sigma %.4g mm per axis derived from the residuals of a least-squares fit of "
                "the %zu fit holes: sqrt(sum |r|^2 / (3n - 6)) with %.0f degrees of freedom "
                "(includes the part's shape error; pass --sigma MM to use your own)",
                out.sigma_mm, n, dof);
  out.how = buf;
  return std::optional<SigmaSource>(out);
}

void PrintTable(const BaseDetectionSummary& s, const Acceptance& acc, const SigmaSource& sigma) {
  const XyzAbc f = XyzAbcFromRigid(s.actual_from_nominal);
  std::printf("method            %s\n", BaseMethodName(s.method));
  if (sigma.derived) std::printf("note: %s\n", sigma.how.c_str());
  std::printf("actual_from_nominal (p_actual = C * p_nominal, robot base, mm / deg)\n");
  std::printf("  X %12.4f  Y %12.4f  Z %12.4f\n  A %12.6f  B %12.6f  C %12.6f\n", f.x, f.y, f.z,
              f.a, f.b, f.c);
  std::printf("\n%-10s %-5s %10s %10s %10s %10s\n", "hole", "role", "dx mm", "dy mm", "dz mm",
              "|d| mm");
  for (const auto* list : {&s.residuals, &s.check_residuals}) {
    for (const auto& r : *list) {
      std::printf("%-10s %-5s %10.4f %10.4f %10.4f %10.4f\n", r.id.c_str(), HoleRoleName(r.role),
                  r.d_mm.x(), r.d_mm.y(), r.d_mm.z(), r.norm_mm);
    }
  }
  std::printf("fit rms %.4f mm, max %.4f mm", s.rms_mm, s.max_mm);
  if (!s.check_residuals.empty())
    std::printf("; check rms %.4f mm, max %.4f mm", s.check_rms_mm, s.check_max_mm);
  std::printf("\n\n%-16s %12s %12s %10s\n", "distance", "nominal mm", "measured mm", "diff mm");
  for (const auto& d : s.distances) {
    std::printf("%-16s %12.4f %12.4f %10.4f\n", (d.id_a + "-" + d.id_b).c_str(), d.nominal_mm,
                d.measured_mm, d.diff_mm);
  }
  if (!s.target_errors.empty()) {
    std::printf("\npredicted error at targets (1 sigma per axis, rms radial, 95 %% radius; mm)\n");
    for (const auto& t : s.target_errors) {
      std::printf("  (%.1f, %.1f, %.1f): x %.4f y %.4f z %.4f rms radial %.4f r95 %.4f\n",
                  t.p_nominal_mm.x(), t.p_nominal_mm.y(), t.p_nominal_mm.z(), t.sigma_xyz_mm.x(),
                  t.sigma_xyz_mm.y(), t.sigma_xyz_mm.z(), t.sigma_norm_mm, t.radius95_mm);
    }
  }
  for (const auto& w : s.warnings) std::printf("\nwarning: %s\n", w.c_str());
  std::printf("\nverdict: %s\n", VerdictName(acc.verdict));
  for (const auto& r : acc.reasons) std::printf("  - %s\n", r.c_str());
}

int RunSolve(const SolveArgs& a) {
  auto method = ParseBaseMethod(a.method);
  if (!method)
    return ReportError(
        MakeError(ErrorCode::kInvalidArgument, "--method must be direct, lsq or two-hole"));
  auto nominal = ReadHoleCsv(a.nominal);
  if (!nominal) return ReportError(nominal.error());
  auto measured = ReadHoleCsv(a.measured);
  if (!measured) return ReportError(measured.error());
  BaseDetectionOptions o;
  o.method = *method;
  o.hole_sigma_mm = a.sigma_mm;
  o.ceres_refine = a.ceres || a.loss != "none";
  if (a.loss == "huber")
    o.loss = RobustLoss::kHuber;
  else if (a.loss == "cauchy")
    o.loss = RobustLoss::kCauchy;
  else if (a.loss != "none")
    return ReportError(
        MakeError(ErrorCode::kInvalidArgument, "--loss must be none, huber or cauchy"));
  o.loss_scale_mm = a.loss_scale_mm;
  if (!a.targets.empty()) {
    auto t = ReadTargetCsv(a.targets);
    if (!t) return ReportError(t.error());
    o.targets_nominal = *t;
  }
  SigmaSource sigma;
  sigma.sigma_mm = a.sigma_mm;
  if (!o.targets_nominal.empty() && a.sigma_mm <= 0) {
    auto derived = DeriveSigma(nominal->holes, measured->holes, o);
    if (!derived) return ReportError(derived.error());
    if (*derived) {
      sigma = **derived;
      o.hole_sigma_mm = sigma.sigma_mm;
    }
  }
  auto s = DetectBase(nominal->holes, measured->holes, o);
  if (!s)
    return ReportError(MakeError(s.error().code, Locate(s.error().message, *nominal, *measured)));
  const Acceptance acc = AcceptBaseDetection(*s);
  if (a.json) {
    // The same schema as a base-detection result in a session file (`session show --json`):
    // method, options, summary (core/codec/json_tables.h), verdict, reasons.
    nlohmann::json j = {{"method", BaseMethodName(s->method)},
                        {"options", codec::ToJson(o)},
                        {"summary", codec::ToJson(*s)},
                        {"verdict", VerdictName(acc.verdict)},
                        {"reasons", acc.reasons}};
    if (o.hole_sigma_mm > 0) {
      j["hole_sigma_mm"] = o.hole_sigma_mm;
      j["hole_sigma_source"] = sigma.derived ? sigma.how : "--sigma";
    }
    PrintJson(j);
  } else {
    PrintTable(*s, acc, sigma);
  }
  return kExitOk;
}

void Setup(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* sub = app.add_subcommand(
      "solve", "Compensation frame actual_from_nominal from nominal and measured holes");
  sub->add_option("--method", args->method, "direct | lsq | two-hole")
      ->check(CLI::IsMember({"direct", "lsq", "two-hole"}))
      ->capture_default_str();
  sub->add_option("--nominal", args->nominal,
                  "CSV: id,x,y,z[,nx,ny,nz][,weight][,role] (mm, robot base)")
      ->required();
  sub->add_option("--measured", args->measured,
                  "CSV of the measured holes, same columns, matched by id")
      ->required();
  sub->add_option("--sigma", args->sigma_mm,
                  "per-axis standard uncertainty of each measured hole, mm (enables covariance)")
      ->check(NonNegative("mm"));
  sub->add_option("--targets", args->targets,
                  "CSV x,y,z of program holes (nominal) for the predicted error");
  sub->add_flag("--ceres", args->ceres, "lsq: refine the closed form with Ceres");
  sub->add_option("--loss", args->loss, "lsq robust loss: none | huber | cauchy (implies --ceres)")
      ->capture_default_str();
  sub->add_option("--loss-scale", args->loss_scale_mm, "robust loss scale, mm")
      ->check(AnyNumber())
      ->capture_default_str();
  sub->add_flag("--json", args->json, "print one JSON object");
  sub->callback([args, &exit_code] { exit_code = RunSolve(*args); });
}

const bool kRegistered = RegisterCommand(10, &Setup);

}  // namespace
}  // namespace drillcal::cli
