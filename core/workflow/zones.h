#pragma once

// Local compensation zones of a large part (issue 15, item 6; docs/CELL_CONFIG.md, "Zones";
// docs/UNCERTAINTY.md, "Zones"): the rules a cell's zones must satisfy, the configuration each zone
// is measured and solved with, step 4 zone by zone, and one rigid frame over the whole part from
// the same measurements (what the zones are compared with).
#include "core/common/result.h"
#include "core/export/zone_export.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/cell_io.h"
#include "core/workflow/procedure.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace drillcal::workflow {

// The datum holes a zone's method needs at least: least squares 3 fit holes, direct 3 holes (its
// first three), two-hole 2 (its first with a normal).
int ZoneMinDatumHoles(BaseMethod method);

// Every problem of c.zones, each named by its JSON path ("zones[1].datum_holes[0]"): a zone
// without a name or with one used twice, a base index outside 1..32 or used by another zone, an
// unknown datum hole id or program hole index, a hole in two zones (or twice in one), fewer datum
// holes than the zone's method needs, a first datum hole without a normal, a zone without program
// holes, a program hole in no zone, a non-finite nominal base. Part of the structure rules
// (CheckCellConfigStructure): no configuration with such zones is stored or used.
std::vector<CellConfigProblem> CheckZones(const CellConfig& c);

// The configuration zone `index` is measured and solved with: the zone's datum holes (in the
// zone's order), its program holes (in the zone's order), its base index and its nominal base
// (the workpiece's when it has none); everything else the cell's; no zones. kInvalidArgument when
// the index is out of range or the zones break a rule (the first problem).
Result<CellConfig> ZoneConfig(const CellConfig& c, std::size_t index);

// `cfg` with the compensation zones of the JSON file `path` (the cell configuration's "zones"
// list, or {"zones": [...]}), read and checked by the cell configuration's reader (every problem
// named by its path, the file's name in front): what `drillcal-cli simulate --zones` and the GUI's
// virtual-cell zones setting put on the virtual cell's configuration.
Result<CellConfig> WithZonesFile(const CellConfig& cfg, const std::string& path);

// The outline the 3D view draws around a zone: the convex hull of `points` (its datum holes, robot
// base mm) in their best-fit plane, in order around it (closed: the last point joins the first).
// Fewer than three points, or points on one line: the points themselves (two: a segment).
std::vector<Eigen::Vector3d> ZoneOutline(const std::vector<Eigen::Vector3d>& points);

// Step 4 of one zone.
struct ZoneStepResult {
  CompensationZone zone;
  CellConfig config;    // ZoneConfig: config.program_holes[k] is the cell's zone.program_holes[k]
  BaseStepResult base;  // its measured holes and frames (every method that could run)
};

// Step 4 zone by zone, in the order of cfg.zones: each zone's datum holes measured
// (MeasureDatumHole, the normal probed at the zone's first hole) and its frames solved from them
// alone (SolveAllMethods on ZoneConfig). kInvalidArgument when cfg has no zones or they break a
// rule; a device fault stops at the hole it happened at.
Result<std::vector<ZoneStepResult>> RunZonedBaseDetection(CellIo& io, const CellConfig& cfg,
                                                          const HeadCalibration& cal,
                                                          MeasurementSink& sink);

// One rigid frame over the whole part from the holes the zones measured: every measured datum hole
// in cfg.datum_holes' order, solved with cfg (zones ignored) and every program hole. What a single
// BASE_DATA would give the same measurements.
Result<BaseStepResult> SolveWholePart(const CellConfig& cfg, const HeadCalibration& cal,
                                      const std::vector<ZoneStepResult>& zones);

// The frames the zones export: each zone's frame of its method (its correction C), its programmed
// base, its base index and its name as the robot-side name; `comment` on every one. kNotFound
// naming the zone when its method's frame did not solve (with the solver's reason).
Result<std::vector<robot_export::ZoneFrame>> ZoneFrames(const std::vector<ZoneStepResult>& zones,
                                                        const std::string& comment = {});

}  // namespace drillcal::workflow
