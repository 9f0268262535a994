// drillcal-cli export: the compensation frame in KUKA, ABB, Fanuc, JSON or CSV syntax, from a frame
// given on the command line or from a session's newest (or chosen) base-detection result.
#include "app/cli/cli_io.h"
#include "app/cli/cli_numbers.h"
#include "app/cli/cli_sign_in.h"
#include "app/cli/command.h"
#include "core/codec/json_codec.h"
#include "core/export/frame_export.h"
#include "core/export/plausibility_gate.h"
#include "core/session/session_audit_sink.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "core/workflow/cell_config.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace drillcal::cli {
namespace {

using robot_export::ExportFormat;
using robot_export::ExportRequest;

struct ExportArgs {
  std::string format;
  std::string frame, session, corrected_base, name, comment;
  bool correction_only = false;
  int base_index = 1, pr_index = 0;
  CLI::Option* o_base_index = nullptr;
  std::int64_t result_id = 0;
  double max_translation_mm = 50.0, max_rotation_deg = 2.0;
  std::string override_reason, engineer, users_file, users_db;
};

// "X,Y,Z,A,B,C" (mm, deg) -> frame.
Result<Rigid3> ParseXyzAbcArg(const std::string& option, const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    auto n = robot_export::ParseNumber(item);
    if (!n) break;
    v.push_back(*n);
  }
  if (v.size() != 6 || std::count(text.begin(), text.end(), ',') != 5) {
    return MakeError(ErrorCode::kInvalidArgument,
                     option + ": expected six numbers X,Y,Z,A,B,C (mm, deg), got '" + text + "'");
  }
  return RigidFromXyzAbc(XyzAbc{v[0], v[1], v[2], v[3], v[4], v[5]});
}

// What a session stores of the programmed base: device_config.cell_config (written by the GUI and
// by `simulate --save`) holds nominal_base (BASE_nominal, XYZABC mm/deg) and base_index.
struct StoredBase {
  std::optional<Rigid3> nominal_base;
  std::optional<int> base_index;
  // The part's datum and program holes, where the plausibility gate judges the correction (empty
  // when the stored configuration cannot be read: the gate then judges |t|).
  std::vector<NamedPoint> part_points;
};

Result<StoredBase> StoredBaseOf(const session::SessionMetadata& m, const std::string& file) {
  StoredBase out;
  const nlohmann::json& dc = m.device_config;
  if (!dc.is_object() || !dc.contains("cell_config") || !dc["cell_config"].is_object()) return out;
  const nlohmann::json& cc = dc["cell_config"];
  const std::string where = "'" + file + "': device_config.cell_config.";
  if (cc.contains("nominal_base")) {
    auto b = codec::FromJson<XyzAbc>(cc["nominal_base"], where + "nominal_base");
    if (!b) return b.error();
    out.nominal_base = RigidFromXyzAbc(*b);
  }
  if (cc.contains("base_index")) {
    if (!cc["base_index"].is_number_integer()) {
      return MakeError(ErrorCode::kParse, where + "base_index is not an integer");
    }
    out.base_index = cc["base_index"].get<int>();
  }
  if (auto cfg = workflow::CellConfigFromJson(cc)) {
    out.part_points = PartPoints(cfg->datum_holes, cfg->program_holes);
  }
  return out;
}

// Collects gate entries for an export without a session: they go into the export's comment.
struct CommentAuditSink : AuditSink {
  std::string text;
  Status Record(const std::string& who, const std::string& what,
                const nlohmann::json& details) override {
    text = what + " by " + who;
    if (details.contains("override_reason"))
      text += ": " + details["override_reason"].get<std::string>();
    return Ok{};
  }
};

int RunExport(const ExportArgs& a) {
  auto format = robot_export::ParseExportFormat(a.format);
  if (!format)
    return ReportError(
        MakeError(ErrorCode::kInvalidArgument, "--format must be kuka, abb, fanuc, json or csv"));
  if (a.frame.empty() == a.session.empty()) {
    return ReportError(MakeError(ErrorCode::kInvalidArgument,
                                 "give either --frame X,Y,Z,A,B,C or --session FILE"));
  }
  if (a.correction_only && !a.corrected_base.empty()) {
    return ReportError(MakeError(ErrorCode::kInvalidArgument,
                                 "--correction-only and --corrected-base exclude each other"));
  }
  if (a.override_reason.empty() != a.engineer.empty()) {
    return ReportError(MakeError(ErrorCode::kInvalidArgument,
                                 "--override REASON and --engineer NAME go together"));
  }
  ExportRequest req;
  req.base_index = a.base_index;
  req.pr_index = a.pr_index;
  req.name = a.name;
  req.comment = a.comment;
  std::optional<Verdict> verdict;
  std::vector<std::string> reasons;
  std::vector<NamedPoint> part_points;
  if (!a.frame.empty()) {
    auto c = ParseXyzAbcArg("--frame", a.frame);
    if (!c) return ReportError(c.error());
    req.actual_from_nominal = *c;
  } else {
    auto reader = session::SessionReader::Open(a.session);
    if (!reader) return ReportError(reader.error());
    Result<session::ResultRecord> chosen = MakeError(ErrorCode::kInternal, "");
    if (a.result_id > 0) {
      auto all = (*reader)->Results(session::Step::kBaseDetection);
      if (!all) return ReportError(all.error());
      auto it = std::find_if(all->begin(), all->end(),
                             [&](const auto& r) { return r.id == a.result_id; });
      if (it == all->end()) {
        return ReportError(MakeError(ErrorCode::kInvalidArgument,
                                     "--result " + std::to_string(a.result_id) +
                                         ": no base-detection result with that id in '" +
                                         a.session + "'"));
      }
      chosen = *it;
    } else {
      chosen = (*reader)->LatestResult(session::Step::kBaseDetection);
      if (!chosen) {
        return ReportError(
            MakeError(ErrorCode::kInvalidArgument,
                      chosen.error().message + "; run `drillcal-cli session resolve` first"));
      }
    }
    auto summary = codec::FromJson<BaseDetectionSummary>(chosen->summary,
                                                         "result " + std::to_string(chosen->id));
    if (!summary) return ReportError(summary.error());
    req.actual_from_nominal = summary->actual_from_nominal;
    verdict = chosen->verdict;
    reasons = chosen->reasons;
    auto s = (*reader)->Session();
    if (!s) return ReportError(s.error());
    // The session's programmed base: exported as C * BASE_nominal, in the base the cell uses, as
    // the GUI does; --corrected-base replaces it, --correction-only exports C itself.
    auto stored = StoredBaseOf(s->metadata, a.session);
    if (!stored) return ReportError(stored.error());
    std::string base_source;
    if (stored->nominal_base && a.corrected_base.empty() && !a.correction_only) {
      req.nominal_base = stored->nominal_base;
      base_source = "BASE_nominal from the session's cell configuration";
    }
    if (stored->base_index && a.o_base_index->count() == 0) req.base_index = *stored->base_index;
    part_points = stored->part_points;
    if (req.comment.empty()) {
      req.comment = "session " + s->uuid + ", result " + std::to_string(chosen->id) + " (" +
                    chosen->method + ", " + VerdictName(chosen->verdict) + ")";
      if (!base_source.empty()) req.comment += "; " + base_source;
    }
  }
  if (!a.corrected_base.empty()) {
    auto n = ParseXyzAbcArg("--corrected-base", a.corrected_base);
    if (!n) return ReportError(n.error());
    req.nominal_base = *n;
  }
  if (auto v = req.Validate(*format); !v.ok()) return ReportError(v.error());

  robot_export::PlausibilityLimits limits;
  limits.max_translation_mm = a.max_translation_mm;
  limits.max_rotation_deg = a.max_rotation_deg;
  limits.points = part_points;
  const std::string context = std::string("export ") + a.format;
  if (verdict == Verdict::kRed && a.override_reason.empty()) {
    std::string why = reasons.empty() ? "" : ": " + reasons.front();
    return ReportError(
        MakeError(ErrorCode::kRefused,
                  "refused: the base-detection result has verdict red" + why +
                      "; re-measure, or have an engineer pass --override and --engineer"));
  }
  const bool beyond_limits =
      !robot_export::CheckPlausibility(req.actual_from_nominal, limits).within;
  const bool needs_override = beyond_limits || verdict == Verdict::kRed;
  // The engineer signs the override with the password from stdin (docs/ROLES.md); the audit and
  // the export name the verified user and role, never the typed name.
  std::optional<robot_export::Override> decision;
  std::string engineer;
  if (!a.override_reason.empty()) {
    const auth::Action action = !beyond_limits && verdict == Verdict::kRed
                                    ? auth::Action::kAcceptResult
                                    : auth::Action::kOverridePlausibilityGate;
    auto user = SignInWithPassword({a.users_file, a.users_db}, a.engineer, action);
    if (!user) return ReportError(user.error());
    engineer = auth::AuditName(*user);
    decision = robot_export::Override{engineer, a.override_reason};
  }
  if (!a.session.empty() && needs_override && decision) {
    // The override goes into the session's audit log (an older file: into its migrated copy).
    session::OpenOptions open;
    open.who = engineer;
    auto w = session::SessionWriter::Open(a.session, open);
    if (!w) return ReportError(w.error());
    if (!(*w)->migrated_from().empty()) {
      PrintError("note: '" + a.session +
                 "' has an older schema; the override is recorded in the migrated copy '" +
                 (*w)->path() + "'");
    }
    session::SessionAuditSink sink(**w);
    if (verdict == Verdict::kRed) {
      auto id = (*w)->Audit(engineer, session::Step::kExport,
                            "export of a red result overridden: " + a.override_reason);
      if (!id) return ReportError(id.error());
    }
    if (auto s = robot_export::ApplyPlausibilityGate(req.actual_from_nominal, limits, decision,
                                                     &sink, context, engineer);
        !s.ok()) {
      return ReportError(s.error());
    }
  } else {
    CommentAuditSink sink;
    if (auto s =
            robot_export::ApplyPlausibilityGate(req.actual_from_nominal, limits, decision, &sink,
                                                context, engineer.empty() ? "operator" : engineer);
        !s.ok()) {
      return ReportError(s.error());
    }
    if (verdict == Verdict::kRed)
      sink.text = "export of a red result overridden by " + engineer + ": " + a.override_reason;
    if (!sink.text.empty()) {
      req.comment = req.comment.empty() ? sink.text : req.comment + "; " + sink.text;
      if (req.comment.size() > 200) req.comment = req.comment.substr(0, 200);
      PrintError("note: " + sink.text);
    }
  }
  if (verdict == Verdict::kAmber) {
    PrintError("warning: the base-detection result has verdict amber" +
               (reasons.empty() ? "" : ": " + reasons.front()));
  }
  auto text = robot_export::WriteExport(*format, req);
  if (!text) return ReportError(text.error());
  std::cout << *text;
  return kExitOk;
}

void Setup(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* sub = app.add_subcommand("export",
                                     "Print the corrected base C * BASE_nominal (a session's "
                                     "stored base, or --corrected-base) or the correction C = "
                                     "actual_from_nominal in robot syntax");
  sub->add_option("--format", a->format, "kuka | abb | fanuc | json | csv")->required();
  sub->add_option("--frame", a->frame,
                  "the correction C as X,Y,Z,A,B,C (mm, deg; KUKA convention)");
  sub->add_option("--session", a->session,
                  "take C from this session's newest base-detection result and BASE_nominal and "
                  "the base index from its cell configuration");
  sub->add_option("--result", a->result_id, "with --session: the id of the result to export")
      ->check(WholeNumberIn(1, 2147483647));
  a->o_base_index = sub->add_option("--base-index", a->base_index,
                                    "KUKA BASE_DATA[n] (1..32) / Fanuc UFRAME[k] (1..9); default: "
                                    "the session's base, else 1")
                        ->check(AnyWholeNumber());
  sub->add_option("--pr-index", a->pr_index, "Fanuc PR[n] (default: the base index)")
      ->check(AnyWholeNumber());
  sub->add_option("--name", a->name,
                  "base name / wobjdata name / PR comment (default drillcal_base<n>)");
  sub->add_option("--corrected-base", a->corrected_base,
                  "the programmed base BASE_nominal as X,Y,Z,A,B,C; the robot then gets C * "
                  "BASE_nominal (with --session: replaces the session's BASE_nominal)");
  sub->add_flag("--correction-only", a->correction_only,
                "with --session: export the correction C itself, not C * the session's "
                "BASE_nominal (for a program written in robot base coordinates)");
  sub->add_option("--comment", a->comment, "one line written as a comment into the export");
  sub->add_option("--max-translation", a->max_translation_mm, "plausibility limit on |t| of C, mm")
      ->check(NonNegative("mm"))
      ->capture_default_str();
  sub->add_option("--max-rotation", a->max_rotation_deg,
                  "plausibility limit on the rotation of C, deg")
      ->check(NonNegative("deg"))
      ->capture_default_str();
  sub->add_option("--override", a->override_reason,
                  "engineer's reason to pass a frame beyond the limits (or a red result)");
  sub->add_option("--engineer", a->engineer,
                  "the engineer who signs the override: signed in against the users file, the "
                  "password read from stdin (recorded in the audit log as NAME (role))");
  sub->add_option("--users", a->users_file,
                  "users file for --engineer (default $XDG_CONFIG_HOME or ~/.config: "
                  "drillcal/users.json)");
  sub->add_option("--users-db", a->users_db,
                  "the plant database's users for --engineer instead of a file (libpq URI, "
                  "docs/ROLES.md)");
  sub->callback([a, &exit_code] { exit_code = RunExport(*a); });
}

const bool kRegistered = RegisterCommand(70, &Setup);

}  // namespace
}  // namespace drillcal::cli
