#include "core/export/zone_export.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/geometry/rotation.h"

#include <cmath>
#include <map>
#include <set>

namespace drillcal::robot_export {

Result<std::vector<ZoneExportText>> WriteZoneExports(ExportFormat format,
                                                     const std::vector<ZoneFrame>& zones) {
  const auto bad = [](const std::string& m) { return MakeError(ErrorCode::kInvalidArgument, m); };
  if (zones.empty()) return bad(DRILLCAL_TEXT("no zones to export"));
  std::set<std::string> names;
  std::map<int, std::string> bases, registers;
  for (const ZoneFrame& z : zones) {
    if (z.zone.empty()) return bad(DRILLCAL_TEXT("a zone to export has no name"));
    if (!names.insert(z.zone).second)
      return bad(Format(DRILLCAL_TEXT("two zones to export are named '%s'"), z.zone.c_str()));
    if (auto s = z.request.Validate(format); !s)
      return bad(Format(DRILLCAL_TEXT("zone '%s': "), z.zone.c_str()) + s.error().message);
    if (format != ExportFormat::kAbb) {
      if (auto [it, fresh] = bases.emplace(z.request.base_index, z.zone); !fresh)
        return bad(Format(DRILLCAL_TEXT("zones '%s' and '%s' are both base %d: one frame would "
                                        "overwrite the other in the robot"),
                          it->second.c_str(), z.zone.c_str(), z.request.base_index));
    }
    if (format == ExportFormat::kFanuc) {
      if (auto [it, fresh] = registers.emplace(z.request.EffectivePrIndex(), z.zone); !fresh)
        return bad(Format(DRILLCAL_TEXT("zones '%s' and '%s' both use PR[%d]"), it->second.c_str(),
                          z.zone.c_str(), z.request.EffectivePrIndex()));
    }
  }
  if (format == ExportFormat::kAbb) {
    std::set<std::string> ids;
    for (const ZoneFrame& z : zones)
      if (!ids.insert(z.request.EffectiveName()).second)
        return bad(Format(DRILLCAL_TEXT("two zones would declare wobjdata '%s': give each zone its "
                                        "own name"),
                          z.request.EffectiveName().c_str()));
  }
  std::vector<ZoneExportText> out;
  for (const ZoneFrame& z : zones) {
    ZoneExportText t;
    t.zone = z.zone;
    t.base_index = z.request.base_index;
    auto text = WriteExport(format, z.request);
    if (!text)
      return MakeError(text.error().code,
                       Format(DRILLCAL_TEXT("zone '%s': "), z.zone.c_str()) + text.error().message);
    t.text = std::move(*text);
    auto parsed = ParseExport(format, t.text);
    if (!parsed)
      return MakeError(ErrorCode::kInternal,
                       Format(DRILLCAL_TEXT("zone '%s': its %s text does not read back: "),
                              z.zone.c_str(), ExportFormatName(format)) +
                           parsed.error().message);
    t.read_back = std::move(*parsed);
    const Rigid3 want = z.request.ExportedFrame();
    t.read_back_mm = (t.read_back.frame.translation() - want.translation()).norm();
    t.read_back_deg =
        RadToDeg(Eigen::AngleAxisd(want.linear().transpose() * t.read_back.frame.linear()).angle());
    const bool index_ok =
        format == ExportFormat::kAbb || t.read_back.base_index == z.request.base_index;
    if (!(t.read_back_mm <= kZoneReadBackMm && t.read_back_deg <= kZoneReadBackDeg) || !index_ok)
      return MakeError(
          ErrorCode::kInternal,
          Format(DRILLCAL_TEXT("zone '%s': its %s text reads back as base %d, %s mm "
                               "and %s deg off the frame written"),
                 z.zone.c_str(), ExportFormatName(format), t.read_back.base_index,
                 std::to_string(t.read_back_mm).c_str(), std::to_string(t.read_back_deg).c_str()));
    out.push_back(std::move(t));
  }
  return out;
}

Result<std::vector<RobotWriteOutcome>> WriteZoneBasesToRobot(FrameWriter& writer,
                                                             const std::vector<ZoneWrite>& zones,
                                                             AuditSink& audit,
                                                             const ConfirmWrite& confirm) {
  // The same rules as the files': checked on every zone before the first write.
  std::vector<ZoneFrame> frames;
  for (const ZoneWrite& z : zones) frames.push_back({z.zone, z.request.frame});
  if (auto texts = WriteZoneExports(ExportFormat::kKuka, frames); !texts) return texts.error();
  std::vector<RobotWriteOutcome> out;
  std::string written;
  for (const ZoneWrite& z : zones) {
    auto r = WriteBaseToRobot(writer, z.request, audit, confirm);
    if (!r) {
      Error e = r.error();
      e.message = Format(DRILLCAL_TEXT("zone '%s' (BASE_DATA[%d]): "), z.zone.c_str(),
                         z.request.frame.base_index) +
                  e.message + "; " +
                  (written.empty() ? std::string(DRILLCAL_TEXT("no zone's base was written"))
                                   : Format(DRILLCAL_TEXT("the bases of %s were written before"),
                                            written.c_str()));
      return e;
    }
    written += (written.empty() ? "zone '" : ", zone '") + z.zone + "'";
    out.push_back(std::move(*r));
  }
  return out;
}

}  // namespace drillcal::robot_export
