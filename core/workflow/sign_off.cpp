#include "core/workflow/sign_off.h"

#include "core/common/format.h"

#include <nlohmann/json.hpp>

#include <string>

namespace drillcal::workflow {
namespace {

std::string BaseValue(int base_index, const XyzAbc& v) {
  return "BASE_DATA[" + std::to_string(base_index) + "] = {" +
         Format("X %.3f, Y %.3f, Z %.3f, A %.4f, B %.4f, C %.4f", v.x, v.y, v.z, v.a, v.b, v.c) +
         "}";
}

// The one audit entry of a sign-off: by the signer, in the export step.
Status Record(session::SessionWriter& writer, const auth::SignedInUser& signer,
              const std::string& written, nlohmann::json details) {
  const std::string who = auth::AuditName(signer);
  details["signed_by"] = signer.name;
  details["role"] = auth::RoleName(signer.role);
  auto a = writer.Audit(who, session::Step::kExport,
                        "electronic sign-off by " + who + ": writing " + written, details);
  if (!a) return a.error();
  return Ok{};
}

}  // namespace

Status RecordRobotWriteSignOff(session::SessionWriter& writer, const auth::SignedInUser& signer,
                               const robot_export::WritePreview& preview) {
  const XyzAbc& v = preview.replacement;
  return Record(writer, signer, BaseValue(preview.base_index, v) + " to " + preview.target,
                {{"target", preview.target},
                 {"base_index", preview.base_index},
                 {"base_name", preview.name},
                 {"value", v.ToArray()},
                 {"previous", preview.current.ToArray()},
                 {"verdict", VerdictName(preview.verdict.verdict)},
                 {"gate_overridden", preview.gate_overridden}});
}

Status RecordZoneWriteSignOff(session::SessionWriter& writer, const auth::SignedInUser& signer,
                              const std::vector<ZoneWriteLine>& zones) {
  std::string bases;
  nlohmann::json list = nlohmann::json::array();
  for (const ZoneWriteLine& z : zones) {
    const robot_export::WritePreview& p = z.preview;
    bases += (bases.empty() ? "" : "; ") + std::string("zone '") + z.zone + "' " +
             BaseValue(p.base_index, p.replacement);
    list.push_back({{"zone", z.zone},
                    {"base_index", p.base_index},
                    {"base_name", p.name},
                    {"frame", p.frame_description},
                    {"value", p.replacement.ToArray()},
                    {"previous", p.current.ToArray()},
                    {"verdict", VerdictName(p.verdict.verdict)},
                    {"gate_overridden", p.gate_overridden}});
  }
  const std::string target = zones.empty() ? std::string() : zones.front().preview.target;
  return Record(writer, signer, "every zone's base: " + bases + " to " + target,
                {{"target", target}, {"zones", list}});
}

}  // namespace drillcal::workflow
