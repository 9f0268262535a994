#pragma once

// Synthetic base-detection data with known truth, for the session tests: nominal holes, a true
// compensation frame C, a head calibration and the raw observations the head would report
// (PredictObservation), so a re-solve must reproduce C.

#include "core/basedetect/hole.h"
#include "core/model/measurement_model.h"
#include "core/session/measurement_kinds.h"
#include "core/session/session_writer.h"

#include <string>
#include <vector>

namespace drillcal::session::test {

struct SyntheticBase {
  HeadCalibration calibration;
  NominalHoles nominal;
  Rigid3 truth = Rigid3::Identity();  // actual_from_nominal
  std::vector<HoleCapture> captures;  // one per nominal hole, P1 with a measured normal
};

// Four holes on a tilted panel 2 m in front of the robot; C = (1.2, -0.8, 0.5 mm, 0.3, -0.1, 0.05
// deg).
SyntheticBase MakeSyntheticBase();
// The same panel and truth seen by a head with `calibration` (the captures are what that head
// reports).
SyntheticBase MakeSyntheticBase(const HeadCalibration& calibration);

// A small 8-bit test image whose pixels all equal `value`.
std::vector<std::uint8_t> TestPng(int value);

// Stores the base-detection inputs of `data` in a session (head calibration, nominal holes, one
// capture per hole with an image) and returns the measurement ids.
std::vector<std::int64_t> StoreBaseDetection(SessionWriter& w, const SyntheticBase& data);

// Writes a schema v1 session (as drillcal 0.0.x did) holding `data` and one lsq result; fixed
// timestamps, so two calls write the same content.
Status WriteV1Session(const std::string& path, const SyntheticBase& data);

}  // namespace drillcal::session::test
