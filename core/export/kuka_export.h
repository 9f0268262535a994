#pragma once

// KUKA KRC: BASE_DATA[n] / BASE_NAME[n,] lines for $config.dat, a KRL snippet, and the KRL FRAME
// value syntax shared with the devices layer (KUKAVARPROXY reads and writes these strings).

#include "core/common/result.h"
#include "core/export/frame_export.h"
#include "core/geometry/pose.h"

#include <string>
#include <vector>

namespace drillcal::robot_export {

// KRL FRAME aggregate "{X 1.0000000,Y ...,C ...}" (mm, deg) with `decimals` decimals.
std::string FormatKukaFrame(const XyzAbc& frame, int decimals = kLinearDecimals);

// Parses a KRL FRAME value: "{X 1,Y 2,Z 3,A 4,B 5,C 6}" or the controller's "{FRAME: X 1, Y 2,
// ...}"; components in any order, each exactly once, exponents allowed ("2.2E-12").
Result<XyzAbc> ParseKukaFrame(const std::string& value);

// One base found in $config.dat-style text.
struct KukaBase {
  int index = 0;
  XyzAbc frame;
  std::string name;  // empty when no BASE_NAME line
  int line = 0;      // 1-based line of its BASE_DATA
};

// Every BASE_DATA[n] (and BASE_NAME[n,]) in a text such as $config.dat; other lines are ignored.
// A base assigned twice with different values is an error.
Result<std::vector<KukaBase>> ParseKukaBases(const std::string& text);

// The KUKA export text: comment header with the correction and BASE_nominal, the $config.dat lines
// and a KRL snippet that sets and selects the base.
Result<std::string> WriteKuka(const ExportRequest& request);
Result<ParsedExport> ParseKuka(const std::string& text);

}  // namespace drillcal::robot_export
