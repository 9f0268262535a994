// drillcal-cli export: the compensation frame in KUKA, ABB, Fanuc, JSON or CSV syntax, from a frame
// given on the command line or from a session's newest (or chosen) base-detection result.
#include "app/cli/cli_io.h"
#include "app/cli/cli_numbers.h"
#include "app/cli/command.h"
#include "core/export/frame_export.h"
#include "core/export/plausibility_gate.h"
#include "core/session/json_codec.h"
#include "core/session/session_audit_sink.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace drillcal::cli {
namespace {

using robot_export::ExportFormat;
using robot_export::ExportRequest;

struct ExportArgs {
  std::string format;
  std::string frame, session, corrected_base, name, comment;
  int base_index = 1, pr_index = 0;
  std::int64_t result_id = 0;
  double max_translation_mm = 50.0, max_rotation_deg = 2.0;
  std::string override_reason, engineer;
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

// Collects gate entries for an export without a session: they go into the export's comment.
struct CommentAuditSink : robot_export::AuditSink {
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
    auto summary = session::FromJson<BaseDetectionSummary>(chosen->summary,
                                                           "result " + std::to_string(chosen->id));
    if (!summary) return ReportError(summary.error());
    req.actual_from_nominal = summary->actual_from_nominal;
    verdict = chosen->verdict;
    reasons = chosen->reasons;
    if (req.comment.empty()) {
      auto s = (*reader)->Session();
      req.comment = "session " + (s ? s->uuid : a.session) + ", result " +
                    std::to_string(chosen->id) + " (" + chosen->method + ", " +
                    VerdictName(chosen->verdict) + ")";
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
  std::optional<robot_export::Override> decision;
  if (!a.override_reason.empty()) decision = robot_export::Override{a.engineer, a.override_reason};
  const std::string context = std::string("export ") + a.format;
  if (verdict == Verdict::kRed && !decision) {
    std::string why = reasons.empty() ? "" : ": " + reasons.front();
    return ReportError(
        MakeError(ErrorCode::kRefused,
                  "refused: the base-detection result has verdict red" + why +
                      "; re-measure, or have an engineer pass --override and --engineer"));
  }
  const bool needs_override =
      !robot_export::CheckPlausibility(req.actual_from_nominal, limits).within ||
      verdict == Verdict::kRed;
  if (!a.session.empty() && needs_override && decision) {
    // The override goes into the session's audit log (an older file: into its migrated copy).
    session::OpenOptions open;
    open.who = a.engineer;
    auto w = session::SessionWriter::Open(a.session, open);
    if (!w) return ReportError(w.error());
    if (!(*w)->migrated_from().empty()) {
      PrintError("note: '" + a.session +
                 "' has an older schema; the override is recorded in the migrated copy '" +
                 (*w)->path() + "'");
    }
    session::SessionAuditSink sink(**w);
    if (verdict == Verdict::kRed) {
      auto id = (*w)->Audit(a.engineer, session::Step::kExport,
                            "export of a red result overridden: " + a.override_reason);
      if (!id) return ReportError(id.error());
    }
    if (auto s = robot_export::ApplyPlausibilityGate(req.actual_from_nominal, limits, decision,
                                                     &sink, context, a.engineer);
        !s.ok()) {
      return ReportError(s.error());
    }
  } else {
    CommentAuditSink sink;
    if (auto s = robot_export::ApplyPlausibilityGate(req.actual_from_nominal, limits, decision,
                                                     &sink, context,
                                                     a.engineer.empty() ? "operator" : a.engineer);
        !s.ok()) {
      return ReportError(s.error());
    }
    if (verdict == Verdict::kRed)
      sink.text = "export of a red result overridden by " + a.engineer + ": " + a.override_reason;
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
                                     "Print the compensation frame C = actual_from_nominal (or the "
                                     "corrected base C * BASE_nominal) in robot "
                                     "syntax");
  sub->add_option("--format", a->format, "kuka | abb | fanuc | json | csv")->required();
  sub->add_option("--frame", a->frame,
                  "the correction C as X,Y,Z,A,B,C (mm, deg; KUKA convention)");
  sub->add_option("--session", a->session,
                  "take C from this session's newest base-detection result");
  sub->add_option("--result", a->result_id, "with --session: the id of the result to export")
      ->check(WholeNumberIn(1, 2147483647));
  sub->add_option("--base-index", a->base_index,
                  "KUKA BASE_DATA[n] (1..32) / Fanuc UFRAME[k] (1..9)")
      ->check(AnyWholeNumber())
      ->capture_default_str();
  sub->add_option("--pr-index", a->pr_index, "Fanuc PR[n] (default: the base index)")
      ->check(AnyWholeNumber());
  sub->add_option("--name", a->name,
                  "base name / wobjdata name / PR comment (default drillcal_base<n>)");
  sub->add_option(
      "--corrected-base", a->corrected_base,
      "the programmed base BASE_nominal as X,Y,Z,A,B,C; the robot then gets C * BASE_nominal");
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
                  "name of the engineer who overrides (recorded in the audit log)");
  sub->callback([a, &exit_code] { exit_code = RunExport(*a); });
}

const bool kRegistered = RegisterCommand(70, &Setup);

}  // namespace
}  // namespace drillcal::cli
