// Robot export texts read back (core/export/frame_export.h: ParseExport for KUKA $config.dat /
// BASE_DATA, ABB wobjdata, Fanuc PR/UFRAME, JSON and CSV; the writer's check reads its own output
// and a technician's file may be given back). The first input byte chooses the format.
// Invariants: a parsed frame is finite and a rotation; written again with WriteExport (same index,
// register and name) and parsed, it gives the same frame to 1e-6 mm / 1e-6 rad.

#include "core/export/frame_export.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace drillcal;
  using namespace drillcal::robot_export;
  if (size < 1) return 0;
  const ExportFormat formats[] = {ExportFormat::kKuka, ExportFormat::kAbb, ExportFormat::kFanuc,
                                  ExportFormat::kJson, ExportFormat::kCsv};
  const ExportFormat format = formats[data[0] % 5];
  const std::string text(fuzz::AsView(data + 1, size - 1));
  auto parsed = ParseExport(format, text);
  if (!parsed.ok()) return 0;
  const Rigid3& f = parsed->frame;
  FUZZ_CHECK(f.matrix().allFinite());
  const Eigen::Matrix3d r = f.linear();
  FUZZ_CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-5);
  FUZZ_CHECK(r.determinant() > 0);

  ExportRequest request;
  request.actual_from_nominal = f;
  request.base_index = parsed->base_index;
  request.pr_index = parsed->pr_index;
  request.name = parsed->name;
  if (!request.Validate(format).ok()) return 0;
  auto written = WriteExport(format, request);
  FUZZ_CHECK(written.ok());
  auto again = ParseExport(format, *written);
  if (!again.ok())
    std::fprintf(stderr, "%s\n%s\n", again.error().message.c_str(), written->c_str());
  FUZZ_CHECK(again.ok());
  const FrameDifference d = CompareFrames(f, again->frame);
  if (!(d.translation_mm < 1e-6 * std::max(1.0, f.translation().norm()) && d.rotation_deg < 1e-4)) {
    std::fprintf(stderr, "difference %.3g mm %.3g deg\n%s\n", d.translation_mm, d.rotation_deg,
                 written->c_str());
  }
  FUZZ_CHECK(d.translation_mm < 1e-6 * std::max(1.0, f.translation().norm()));
  FUZZ_CHECK(d.rotation_deg < 1e-4);
  FUZZ_CHECK(again->base_index == parsed->base_index);
  return 0;
}
