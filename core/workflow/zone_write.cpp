#include "core/workflow/zone_write.h"

#include "core/export/kuka_export.h"
#include "core/session/session_audit_sink.h"
#include "core/workflow/open_session.h"

#include <cmath>
#include <utility>

namespace drillcal::workflow {
namespace {

// Passes every call to `inner` and keeps what each successful write read back.
class RecordingWriter : public robot_export::FrameWriter {
 public:
  explicit RecordingWriter(robot_export::FrameWriter& inner) : inner_(inner) {}
  std::string Describe() const override { return inner_.Describe(); }
  Result<XyzAbc> WriteBase(int index, const XyzAbc& base, const std::string& name) override {
    auto r = inner_.WriteBase(index, base, name);
    if (r) read_back.emplace_back(index, *r);
    return r;
  }
  Result<XyzAbc> ReadBase(int index) override { return inner_.ReadBase(index); }
  std::vector<std::pair<int, XyzAbc>> read_back;

 private:
  robot_export::FrameWriter& inner_;
};

bool SameValue(const XyzAbc& a, const XyzAbc& b) {
  const auto x = a.ToArray(), y = b.ToArray();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!(std::abs(x[i] - y[i]) <= 1e-9)) return false;
  return true;
}

std::string ZoneList(const std::vector<ZoneWriteLine>& lines) {
  std::string out;
  for (const ZoneWriteLine& l : lines)
    out += (out.empty() ? "zone '" : ", zone '") + l.zone + "' (BASE_DATA[" +
           std::to_string(l.base_index) + "])";
  return out;
}

}  // namespace

ZoneWriteAttempt WriteZonesToRobot(OpenSession& session, robot_export::FrameWriter& writer,
                                   const std::string& session_path,
                                   const std::optional<robot_export::Override>& gate_override,
                                   const ConfirmZoneWrites& confirm,
                                   const std::function<Status()>& may_write) {
  ZoneWriteAttempt a;
  const CalibrationSession& state = session.state();
  const std::vector<CompensationZone>& zones = state.cfg().zones;
  const auto refuse = [&a](ErrorCode code, const std::string& why) {
    a.outcome = MakeError(code, "Nothing was written: " + why);
    return a;
  };
  if (zones.empty())
    return refuse(ErrorCode::kInvalidArgument,
                  "this session's cell has no compensation zones; write its frame instead.");
  const std::vector<const BaseRun*> runs = state.NewestZoneRuns();
  std::string missing;
  for (std::size_t i = 0; i < zones.size(); ++i)
    if (runs[i] == nullptr) missing += (missing.empty() ? "'" : ", '") + zones[i].name + "'";
  if (!missing.empty())
    return refuse(ErrorCode::kRefused, "zone(s) " + missing +
                                           " have no current frame yet; measure every zone "
                                           "(step 4) first.");
  std::vector<robot_export::ZoneWrite> writes;
  for (std::size_t i = 0; i < zones.size(); ++i) {
    const FrameRef ref{runs[i]->number, zones[i].method};
    auto request = state.RobotWriteRequestFor(session_path, ref, gate_override, session.who());
    if (!request) {
      a.outcome = MakeError(request.error().code,
                            "zone '" + zones[i].name + "': " + request.error().message);
      return a;
    }
    ZoneWriteLine line;
    line.zone = zones[i].name;
    line.base_index = request->frame.base_index;
    line.frame = ref;
    a.zones.push_back(line);
    writes.push_back({zones[i].name, *request});
  }
  session::SessionAuditSink audit(session.writer());
  if (Status may = may_write ? may_write() : Status(Ok{}); !may) {
    (void)audit.Record(session.who(), "robot write of every zone refused: " + may.error().message,
                       {{"zones", ZoneList(a.zones)}});
    a.outcome = may.error();
    return a;
  }
  // Every zone's gate first: a refused correction stops the write before any base is changed.
  for (std::size_t i = 0; i < writes.size(); ++i) {
    const robot_export::RobotWriteRequest& rq = writes[i].request;
    const robot_export::PlausibilityCheck gate =
        robot_export::CheckPlausibility(rq.frame.actual_from_nominal, rq.limits);
    if (!gate.within && !gate_override) {
      a.gate_refused = true;
      (void)audit.Record(session.who(),
                         "robot write of every zone refused by the plausibility gate at zone '" +
                             writes[i].zone + "': " + gate.reason,
                         {{"zones", ZoneList(a.zones)}});
      return refuse(ErrorCode::kRefused, "zone '" + writes[i].zone + "' (BASE_DATA[" +
                                             std::to_string(rq.frame.base_index) +
                                             "]): plausibility gate: " + gate.reason +
                                             "; no zone's base was written.");
    }
    robot_export::WritePreview& p = a.zones[i].preview;
    p.target = writer.Describe();
    p.base_index = rq.frame.base_index;
    p.name = rq.frame.EffectiveName();
    p.replacement = XyzAbcFromRigid(rq.frame.ExportedFrame());
    p.verdict = robot_export::ExportVerdict(rq.frame_acceptance, gate, gate_override);
    p.gate_overridden = !gate.within;
    p.frame_description = rq.frame_description;
    auto current = writer.ReadBase(rq.frame.base_index);
    if (!current) {
      Error e = current.error();
      e.message = "Nothing was written: BASE_DATA[" + std::to_string(rq.frame.base_index) +
                  "] of zone '" + writes[i].zone + "' could not be read from " + p.target +
                  " before the write (" + e.message + ")";
      a.outcome = e;
      return a;
    }
    p.current = *current;
    p.change = CompareFrames(RigidFromXyzAbc(p.current), RigidFromXyzAbc(p.replacement));
  }
  const std::vector<ZoneWriteLine> shown = a.zones;
  if (!confirm || !confirm(shown)) {
    a.cancelled = true;
    (void)audit.Record(session.who(), "write of every zone cancelled by the operator",
                       {{"zones", ZoneList(a.zones)}});
    return refuse(ErrorCode::kRefused, "the operator cancelled the write of " + ZoneList(a.zones) +
                                           "; the controller is unchanged.");
  }
  // What the operator confirmed and signed is what is written: each zone's write goes ahead only
  // while the controller still holds the value shown and the value written is the one signed.
  const auto confirmed = [&shown](const robot_export::WritePreview& p) {
    for (const ZoneWriteLine& q : shown)
      if (q.base_index == p.base_index)
        return SameValue(q.preview.current, p.current) &&
               SameValue(q.preview.replacement, p.replacement);
    return false;
  };
  RecordingWriter recording(writer);
  a.outcome = robot_export::WriteZoneBasesToRobot(recording, writes, audit, confirmed);
  for (const auto& [index, value] : recording.read_back) {
    for (ZoneWriteLine& l : a.zones) {
      if (l.base_index != index) continue;
      l.written = true;
      l.read_back = value;
    }
  }
  if (!a.outcome) {
    a.cancelled = a.outcome.error().code == ErrorCode::kRefused &&
                  a.outcome.error().message.find("cancelled") != std::string::npos;
    return a;
  }
  if (auto s = session.writer().MarkStepCompleted(session::Step::kExport, session.who()); !s)
    a.session_note = "The session could not mark the export completed: " + s.error().message;
  return a;
}

}  // namespace drillcal::workflow
