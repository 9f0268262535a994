// drillcal-cli session: list / show / resolve / check session files (see docs/SESSIONS.md).
#include "app/cli/cli_io.h"
#include "app/cli/cli_numbers.h"
#include "app/cli/cli_sign_in.h"
#include "app/cli/command.h"
#include "core/codec/json_codec.h"
#include "core/session/session_check.h"
#include "core/session/session_library.h"
#include "core/session/session_reader.h"
#include "core/session/session_resolve.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace drillcal::cli {
namespace {

using namespace drillcal::session;

std::string StepOrDash(const std::optional<Step>& s) { return s ? StepName(*s) : "-"; }

nlohmann::json ResumeJson(const ResumePoint& r) {
  return {{"complete", r.complete},
          {"step", r.step ? nlohmann::json(StepName(*r.step)) : nlohmann::json(nullptr)},
          {"measurements_in_step", r.measurements_in_step},
          {"last_measurement_id", r.last_measurement_id},
          {"message", r.message}};
}

// ---------------------------------------------------------------------------------------------
struct ListArgs {
  std::string dir, cell, workpiece, op, verdict, from, to;
  bool recursive = false, json = false;
};

int RunList(const ListArgs& a) {
  SessionFilter f;
  f.cell = a.cell;
  f.workpiece = a.workpiece;
  f.operator_name = a.op;
  f.from_date = a.from;
  f.to_date = a.to;
  f.recursive = a.recursive;
  if (!a.verdict.empty()) {
    auto v = ParseVerdict(a.verdict);
    if (!v)
      return ReportError(
          MakeError(ErrorCode::kInvalidArgument, "--verdict must be green, amber or red"));
    f.verdict = *v;
  }
  auto list = ListSessions(a.dir, f);
  if (!list) return ReportError(list.error());
  if (a.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& l : *list) {
      nlohmann::json j = {{"path", l.path}, {"readable", l.readable}};
      if (!l.readable) {
        j["error"] = l.error;
      } else {
        j.update({{"uuid", l.uuid},
                  {"created_utc", l.created_utc},
                  {"cell", l.cell},
                  {"workpiece", l.workpiece},
                  {"operator", l.operator_name},
                  {"software_version", l.software_version},
                  {"schema_version", l.schema_version},
                  {"measurements", l.measurements},
                  {"results", l.results},
                  {"verdict",
                   l.verdict ? nlohmann::json(VerdictName(*l.verdict)) : nlohmann::json(nullptr)},
                  {"resume", ResumeJson(l.resume)}});
      }
      out.push_back(j);
    }
    PrintJson(out);
    return kExitOk;
  }
  std::printf("%-24s %-7s %-22s %-20s %-20s %-14s %s\n", "created (UTC)", "verdict", "resume",
              "cell", "workpiece", "operator", "file");
  for (const auto& l : *list) {
    if (!l.readable) {
      std::printf("%-24s %-7s %-22s %s\n    %s\n", "-", "-", "unreadable", l.path.c_str(),
                  l.error.c_str());
      continue;
    }
    const std::string resume = l.resume.complete ? "complete" : StepOrDash(l.resume.step);
    std::printf("%-24s %-7s %-22s %-20s %-20s %-14s %s\n", l.created_utc.c_str(),
                l.verdict ? VerdictName(*l.verdict) : "-", resume.c_str(), l.cell.c_str(),
                l.workpiece.c_str(), l.operator_name.c_str(), l.path.c_str());
  }
  std::printf("%zu session(s)\n", list->size());
  return kExitOk;
}

// ---------------------------------------------------------------------------------------------
struct ShowArgs {
  std::string file;
  bool json = false;
};

int RunShow(const ShowArgs& a) {
  auto all = SessionReader::ReadAll(a.file);
  if (!all) return ReportError(all.error());
  const SessionContents& c = *all;
  const SessionMetadata& m = c.session.metadata;
  if (a.json) {
    nlohmann::json planned = nlohmann::json::array();
    for (Step st : m.planned_steps) planned.push_back(StepName(st));
    nlohmann::json j = {{"path", a.file},
                        {"schema_version", c.stored_schema_version},
                        {"session",
                         {{"uuid", c.session.uuid},
                          {"created_utc", m.created_utc},
                          {"cell", m.cell},
                          {"workpiece", m.workpiece},
                          {"operator", m.operator_name},
                          {"software_version", m.software_version},
                          {"device_config", m.device_config},
                          {"planned_steps", planned},
                          {"notes", m.notes}}},
                        {"resume", ResumeJson(c.resume)}};
    nlohmann::json jm = nlohmann::json::array();
    for (const auto& x : c.measurements) {
      jm.push_back({{"id", x.id},
                    {"step", StepName(x.step)},
                    {"kind", x.kind},
                    {"captured_utc", x.captured_utc},
                    {"software_version", x.software_version},
                    {"image_png_bytes", x.image_bytes},
                    {"payload", x.payload}});
    }
    j["measurements"] = jm;
    nlohmann::json jr = nlohmann::json::array();
    for (const auto& x : c.results) {
      jr.push_back({{"id", x.id},
                    {"step", StepName(x.step)},
                    {"method", x.method},
                    {"created_utc", x.created_utc},
                    {"created_by", x.created_by},
                    {"software_version", x.software_version},
                    {"verdict", VerdictName(x.verdict)},
                    {"reasons", x.reasons},
                    {"input_ids", x.input_ids},
                    {"derived_from",
                     x.derived_from ? nlohmann::json(*x.derived_from) : nlohmann::json(nullptr)},
                    {"options", x.options},
                    {"summary", x.summary}});
    }
    j["results"] = jr;
    nlohmann::json ja = nlohmann::json::array();
    for (const auto& x : c.audit) {
      ja.push_back({{"id", x.id},
                    {"at_utc", x.at_utc},
                    {"who", x.who},
                    {"step", x.step ? nlohmann::json(StepName(*x.step)) : nlohmann::json(nullptr)},
                    {"what", x.what},
                    {"details", x.details}});
    }
    j["audit"] = ja;
    nlohmann::json je = nlohmann::json::array();
    for (const auto& x : c.step_events) {
      je.push_back({{"id", x.id},
                    {"step", StepName(x.step)},
                    {"event", x.completed ? "completed" : "started"},
                    {"at_utc", x.at_utc},
                    {"who", x.who}});
    }
    j["step_events"] = je;
    PrintJson(j);
    return kExitOk;
  }
  std::printf(
      "session   %s\nfile      %s (schema v%d)\ncreated   %s by %s\ncell      %s\nworkpiece %s\n"
      "software  %s\nstatus    %s\n",
      c.session.uuid.c_str(), a.file.c_str(), c.stored_schema_version, m.created_utc.c_str(),
      m.operator_name.c_str(), m.cell.c_str(), m.workpiece.c_str(), m.software_version.c_str(),
      c.resume.message.c_str());
  std::printf("\nsteps\n");
  for (Step st : m.planned_steps) {
    int n = 0;
    for (const auto& x : c.measurements) n += x.step == st;
    std::string state = "not started";
    for (const auto& e : c.step_events) {
      if (e.step == st)
        state = std::string(e.completed ? "completed " : "started ") + e.at_utc + " by " + e.who;
    }
    std::printf("  %-22s %3d measurement(s)  %s\n", StepName(st), n, state.c_str());
  }
  std::printf("\nmeasurements (%zu)\n", c.measurements.size());
  for (const auto& x : c.measurements) {
    std::printf("  %4lld %-22s %-18s %s%s\n", static_cast<long long>(x.id), StepName(x.step),
                x.kind.c_str(), x.captured_utc.c_str(),
                x.image_bytes ? (" image " + std::to_string(x.image_bytes) + " B").c_str() : "");
  }
  std::printf("\nresults (%zu)\n", c.results.size());
  for (const auto& x : c.results) {
    std::printf("  %4lld %-22s %-10s %-6s %s by %s", static_cast<long long>(x.id), StepName(x.step),
                x.method.c_str(), VerdictName(x.verdict), x.created_utc.c_str(),
                x.created_by.c_str());
    if (x.derived_from) std::printf(" (re-solves %lld)", static_cast<long long>(*x.derived_from));
    std::printf("\n");
    if (x.step == Step::kBaseDetection) {
      auto sum = codec::FromJson<BaseDetectionSummary>(x.summary);
      if (sum) {
        const XyzAbc c = XyzAbcFromRigid(sum->actual_from_nominal);
        std::printf(
            "       C = X %.4f Y %.4f Z %.4f A %.6f B %.6f C %.6f (mm, deg); rms %.4f mm, max %.4f "
            "mm\n",
            c.x, c.y, c.z, c.a, c.b, c.c, sum->rms_mm, sum->max_mm);
      }
    }
    for (const auto& reason : x.reasons) std::printf("       - %s\n", reason.c_str());
  }
  std::printf("\naudit log (%zu)\n", c.audit.size());
  for (const auto& x : c.audit) {
    std::printf("  %s %-14s %-22s %s\n", x.at_utc.c_str(), x.who.c_str(),
                x.step ? StepName(*x.step) : "-", x.what.c_str());
  }
  return kExitOk;
}

// ---------------------------------------------------------------------------------------------
struct ResolveArgs {
  std::string file, method, loss = "none", check_holes, engineer, users_file, users_db, who,
                            copy_to;
  bool ceres = false, json = false, fresh = false;
  double loss_scale_mm = 0.05, sigma_mm = 0, normal_sigma_deg = 0;
  // Which options were given (the others are inherited from the newest base-detection result).
  CLI::Option *o_ceres = nullptr, *o_loss = nullptr, *o_loss_scale = nullptr, *o_sigma = nullptr,
              *o_normal_sigma = nullptr, *o_check = nullptr;
};

int RunResolve(const ResolveArgs& a) {
  if (!a.who.empty())
    return ReportError(MakeError(ErrorCode::kInvalidArgument,
                                 "--who is gone: name the engineer with --engineer NAME (signed "
                                 "in, the password read from stdin)"));
  ResolveRequest req;
  auto method = ParseBaseMethod(a.method);
  if (!method)
    return ReportError(
        MakeError(ErrorCode::kInvalidArgument, "--method must be direct, lsq or two-hole"));
  std::string inherited;
  if (!a.fresh) {
    // Start from the options of the newest base-detection result (uncertainties, program holes for
    // the predicted errors, check holes), so that the verdicts compare; given flags override.
    auto reader = SessionReader::Open(a.file);
    if (!reader) return ReportError(reader.error());
    if (auto latest = (*reader)->LatestResult(Step::kBaseDetection)) {
      std::vector<std::string> notes;
      auto inherit = ResolveRequestFor(*latest, &notes);
      if (!inherit) return ReportError(inherit.error());
      req = *inherit;
      for (const auto& n : notes) std::fprintf(stderr, "note: %s\n", n.c_str());
      inherited = "options of result " + std::to_string(latest->id);
    }
  }
  req.options.method = *method;
  if (a.o_loss->count() > 0) {
    if (a.loss == "huber") {
      req.options.loss = RobustLoss::kHuber;
    } else if (a.loss == "cauchy") {
      req.options.loss = RobustLoss::kCauchy;
    } else if (a.loss == "none") {
      req.options.loss = RobustLoss::kNone;
    } else {
      return ReportError(
          MakeError(ErrorCode::kInvalidArgument, "--loss must be none, huber or cauchy"));
    }
  }
  if (a.o_ceres->count() > 0) req.options.ceres_refine = a.ceres;
  if (req.options.loss != RobustLoss::kNone) req.options.ceres_refine = true;
  if (req.options.method != BaseMethod::kLeastSquares) {
    // Ceres and robust losses apply to lsq only; inherited ones are dropped, given ones are an
    // error.
    if (a.o_ceres->count() > 0 || a.o_loss->count() > 0) {
      return ReportError(
          MakeError(ErrorCode::kInvalidArgument, "--ceres and --loss apply to --method lsq only"));
    }
    req.options.ceres_refine = false;
    req.options.loss = RobustLoss::kNone;
  }
  if (a.o_loss_scale->count() > 0) req.options.loss_scale_mm = a.loss_scale_mm;
  if (a.o_sigma->count() > 0) req.options.hole_sigma_mm = a.sigma_mm;
  if (a.o_normal_sigma->count() > 0) req.options.normal_sigma_deg = a.normal_sigma_deg;
  if (a.o_check->count() > 0) {
    req.check_ids.clear();
    std::stringstream ids(a.check_holes);
    for (std::string id; std::getline(ids, id, ',');) {
      if (!id.empty()) req.check_ids.push_back(id);
    }
  }
  // A re-solve is an engineer's action (docs/ROLES.md): NAME signs in with the password from stdin;
  // the new result's author and the audit entry are the verified user and role.
  auto engineer =
      SignInWithPassword({a.users_file, a.users_db}, a.engineer, auth::Action::kResolve);
  if (!engineer) return ReportError(engineer.error());
  req.who = auth::AuditName(*engineer);
  req.open.who = req.who;
  req.open.migrated_copy_path = a.copy_to;
  auto out = ResolveBaseDetection(a.file, req);
  if (!out) return ReportError(out.error());
  if (a.json) {
    PrintJson(
        {{"session", out->session_path},
         {"inherited", inherited.empty() ? nlohmann::json(nullptr) : nlohmann::json(inherited)},
         {"migrated_from", out->migrated_from.empty() ? nlohmann::json(nullptr)
                                                      : nlohmann::json(out->migrated_from)},
         {"result_id", out->result_id},
         {"derived_from",
          out->derived_from ? nlohmann::json(*out->derived_from) : nlohmann::json(nullptr)},
         {"verdict", VerdictName(out->acceptance.verdict)},
         {"reasons", out->acceptance.reasons},
         {"notes", out->notes},
         {"summary", codec::ToJson(out->summary)}});
  } else {
    if (!out->migrated_from.empty()) {
      std::printf(
          "'%s' has an older schema: migrated to the copy '%s' (the original is unchanged)\n",
          out->migrated_from.c_str(), out->session_path.c_str());
    }
    const XyzAbc c = XyzAbcFromRigid(out->summary.actual_from_nominal);
    std::printf("stored result %lld (%s) in %s", static_cast<long long>(out->result_id),
                BaseMethodName(out->summary.method), out->session_path.c_str());
    if (out->derived_from)
      std::printf(", re-solving result %lld (kept)", static_cast<long long>(*out->derived_from));
    if (!inherited.empty()) std::printf("; started from the %s", inherited.c_str());
    std::printf("\nactual_from_nominal (p_actual = C * p_nominal, robot base, mm / deg)\n");
    std::printf("  X %12.4f  Y %12.4f  Z %12.4f\n  A %12.6f  B %12.6f  C %12.6f\n", c.x, c.y, c.z,
                c.a, c.b, c.c);
    std::printf("fit rms %.4f mm, max %.4f mm\n", out->summary.rms_mm, out->summary.max_mm);
    for (const auto& n : out->notes) std::printf("note: %s\n", n.c_str());
    for (const auto& w : out->summary.warnings) std::printf("warning: %s\n", w.c_str());
    std::printf("verdict: %s\n", VerdictName(out->acceptance.verdict));
    for (const auto& r : out->acceptance.reasons) std::printf("  - %s\n", r.c_str());
  }
  return out->acceptance.verdict == Verdict::kRed ? kExitFailure : kExitOk;
}

// ---------------------------------------------------------------------------------------------
struct CheckArgs {
  std::string file;
  bool json = false;
};

int RunCheck(const CheckArgs& a) {
  auto report = CheckSession(a.file);
  if (!report) {
    // A path that does not exist is bad input; a file that is damaged, foreign or newer fails the
    // check.
    if (report.error().code == ErrorCode::kIo) return ReportError(report.error());
    if (a.json) {
      PrintJson({{"path", a.file},
                 {"ok", false},
                 {"reason", report.error().message},
                 {"code", ErrorCodeName(report.error().code)}});
    }
    PrintError(report.error().message);
    return kExitFailure;
  }
  if (a.json) {
    PrintJson({{"path", a.file},
               {"ok", true},
               {"schema_version", report->schema_version},
               {"needs_migration", report->needs_migration},
               {"has_wal", report->has_wal},
               {"recovered_copy", report->recovered_copy},
               {"measurements", report->counts.measurements},
               {"images", report->counts.images},
               {"results", report->counts.results},
               {"audit_entries", report->counts.audit_entries},
               {"resume", ResumeJson(report->resume)},
               {"notes", report->notes},
               {"message", report->message}});
  } else {
    std::printf("%s: %s\n", a.file.c_str(), report->message.c_str());
    for (const auto& n : report->notes) std::printf("note: %s\n", n.c_str());
  }
  return kExitOk;
}

void Setup(CLI::App& app, int& exit_code) {
  CLI::App* session =
      app.add_subcommand("session", "List, show, re-solve and check session files (*.drillcal)");
  session->require_subcommand(1);

  auto l = std::make_shared<ListArgs>();
  CLI::App* list =
      session->add_subcommand("list", "Sessions in a folder, newest first, optionally filtered");
  list->add_option("DIR", l->dir, "folder with *.drillcal files")->required();
  list->add_option("--cell", l->cell, "cell name contains (case-insensitive)");
  list->add_option("--workpiece", l->workpiece, "workpiece contains (case-insensitive)");
  list->add_option("--operator", l->op, "operator contains (case-insensitive)");
  list->add_option("--verdict", l->verdict,
                   "verdict of the newest base-detection result: green | amber | red");
  list->add_option("--from", l->from, "created on or after (YYYY-MM-DD or ISO 8601 UTC)");
  list->add_option("--to", l->to, "created on or before (a date includes the whole day)");
  list->add_flag("--recursive", l->recursive, "also search sub-folders");
  list->add_flag("--json", l->json, "print a JSON array");
  list->callback([l, &exit_code] { exit_code = RunList(*l); });

  auto s = std::make_shared<ShowArgs>();
  CLI::App* show = session->add_subcommand("show", "Everything a session holds (read-only)");
  show->add_option("FILE", s->file, "session file")->required();
  show->add_flag("--json", s->json,
                 "print one JSON object (measurement payloads and results in full)");
  show->callback([s, &exit_code] { exit_code = RunShow(*s); });

  auto r = std::make_shared<ResolveArgs>();
  CLI::App* resolve = session->add_subcommand("resolve",
                                              "Re-compute the base detection from the stored raw "
                                              "data with other options (stored as a new result)");
  resolve->add_option("FILE", r->file, "session file")->required();
  resolve->add_option("--method", r->method, "direct | lsq | two-hole")->required();
  r->o_ceres =
      resolve->add_flag("--ceres,!--no-ceres", r->ceres, "lsq: refine the closed form with Ceres");
  r->o_loss = resolve->add_option("--loss", r->loss,
                                  "lsq robust loss: none | huber | cauchy (implies --ceres)");
  r->o_loss_scale = resolve->add_option("--loss-scale", r->loss_scale_mm, "robust loss scale, mm")
                        ->check(AnyNumber());
  r->o_sigma = resolve
                   ->add_option("--sigma", r->sigma_mm,
                                "per-axis uncertainty of each measured hole, mm (covariance)")
                   ->check(NonNegative("mm"));
  r->o_normal_sigma = resolve
                          ->add_option("--normal-sigma", r->normal_sigma_deg,
                                       "two-hole: uncertainty of the normal, deg")
                          ->check(NonNegative("deg"));
  r->o_check = resolve->add_option("--check-holes", r->check_holes,
                                   "comma-separated hole ids kept out of the fit (P4,P5)");
  resolve->add_flag("--fresh", r->fresh,
                    "start from the default options instead of those of the newest result");
  resolve
      ->add_option("--engineer", r->engineer,
                   "the engineer who re-solves: signed in against the users file, the password "
                   "read from stdin (recorded as the author, NAME (role))")
      ->required();
  resolve->add_option("--users", r->users_file,
                      "users file (default $XDG_CONFIG_HOME or ~/.config: drillcal/users.json)");
  resolve->add_option("--users-db", r->users_db,
                      "the plant database's users instead of a file (libpq URI, docs/ROLES.md)");
  // The typed author of older versions: refused with the way to sign in.
  resolve->add_option("--who", r->who)->group("");
  resolve->add_option("--copy-to", r->copy_to,
                      "older files: path of the migrated copy (default <stem>.v2.drillcal)");
  resolve->add_flag("--json", r->json, "print one JSON object");
  resolve->callback([r, &exit_code] { exit_code = RunResolve(*r); });

  auto c = std::make_shared<CheckArgs>();
  CLI::App* check =
      session->add_subcommand("check",
                              "Integrity check without modifying the file: exit 0 intact (says "
                              "where to resume), 1 damaged or not a session");
  check->add_option("FILE", c->file, "session file")->required();
  check->add_flag("--json", c->json, "print one JSON object");
  check->callback([c, &exit_code] { exit_code = RunCheck(*c); });
}

const bool kRegistered = RegisterCommand(71, &Setup);

}  // namespace
}  // namespace drillcal::cli
