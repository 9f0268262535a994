#pragma once

#include "core/basedetect/hole.h"
#include "core/common/result.h"

#include <map>
#include <string>

namespace drillcal {

// Holes read from a CSV file plus the file line of each id (for messages that name the row).
struct HoleCsv {
  HoleList holes;
  std::map<std::string, int> line_of_id;
  std::string source;
};

// Reads a hole CSV: header row; columns id,x,y,z (mm, robot base) required; optional nx,ny,nz
// (unit surface normal, empty cells allowed), weight (> 0), role (fit|check). Any problem is an
// Error naming the file, the line and the problem.
Result<HoleCsv> ReadHoleCsv(const std::string& path);
Result<HoleCsv> ParseHoleCsv(const std::string& text, const std::string& source);

// Reads target points (columns x,y,z, optional id) in mm.
Result<std::vector<Eigen::Vector3d>> ReadTargetCsv(const std::string& path);

}  // namespace drillcal
