#pragma once

#include "core/basedetect/acceptance.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::session {

// Workflow steps of a calibration session, in the order the wizard runs them.
enum class Step {
  kPositionCalibration,   // plate image, detected holes, pixel scale, spindle position
  kDirectionCalibration,  // robot moves with before/after images
  kLaserCalibration,      // gauge heights and laser readings
  kLaserZeroing,          // readings at the safety height
  kBaseDetection,         // datum holes: image, pixel centre, laser reading, robot pose
  kExport,                // compensation frame written / exported
};

// All steps in workflow order.
const std::vector<Step>& AllSteps();

// What every front end calls a step (one table in session_types.cpp).
struct StepInfo {
  Step step;
  const char* name;            // in session files and JSON: "laser_zeroing"
  const char* title;           // in sentences: "laser zero"
  int operator_step;           // the operator's step 1-5 (laser calibration and zero are both 3)
  const char* operator_title;  // that step's title: "Laser calibration & zero"
  const char* slug;            // that step in file names: "3_laser"
};
const StepInfo& InfoOf(Step step);

// "position_calibration", "direction_calibration", "laser_calibration", "laser_zeroing",
// "base_detection", "export"; and back (nullopt for an unknown name).
const char* StepName(Step step);
std::optional<Step> ParseStep(const std::string& name);

// Descriptive data of a session, fixed when it is created.
struct SessionMetadata {
  std::string cell;              // robot cell name ("Cell 3 / KR500")
  std::string workpiece;         // workpiece or program ("WING-L-0042")
  std::string operator_name;     // who runs the session
  std::string software_version;  // empty: this build's drillcal::kVersion
  nlohmann::json device_config = nlohmann::json::object();  // cell and device configuration
  std::vector<Step> planned_steps;  // steps this session intends to run; empty: all six
  std::string notes;
  std::string created_utc;  // empty: now (ISO 8601 UTC); set only for imports and tests
};

// One raw measurement as stored (the PNG blob is read separately, see SessionReader::Image).
struct MeasurementRecord {
  std::int64_t id = 0;
  Step step = Step::kPositionCalibration;
  std::string kind;          // see measurement_kinds.h
  std::string captured_utc;  // ISO 8601 UTC, millisecond resolution
  std::string software_version;
  nlohmann::json payload;        // kind-specific JSON (mm, deg, px)
  std::int64_t image_bytes = 0;  // size of the PNG blob, 0 when none
};

// What a caller hands to SessionWriter::AddResult.
struct NewResult {
  Step step = Step::kBaseDetection;
  std::string method;  // "lsq", "direct", "two-hole", "plate_scale", ...
  nlohmann::json options = nlohmann::json::object();  // the Options struct that produced it
  nlohmann::json summary = nlohmann::json::object();  // the Summary struct
  Verdict verdict = Verdict::kGreen;
  std::vector<std::string> reasons;          // acceptance reasons, worst first
  std::vector<std::int64_t> input_ids;       // measurement ids the result was computed from
  std::optional<std::int64_t> derived_from;  // an earlier result this one re-solves
  std::string created_by;                    // operator or engineer
};

// One computed result as stored.
struct ResultRecord : NewResult {
  std::int64_t id = 0;
  std::string created_utc;
  std::string software_version;
};

// One append-only audit entry.
struct AuditRecord {
  std::int64_t id = 0;
  std::string at_utc;
  std::string who;
  std::optional<Step> step;  // nullopt: about the session as a whole
  std::string what;          // one sentence
  nlohmann::json details = nlohmann::json::object();
};

// A step start/completion marker.
struct StepEvent {
  std::int64_t id = 0;
  Step step = Step::kPositionCalibration;
  bool completed = false;  // false: started (or re-opened)
  std::string at_utc;
  std::string who;
};

// Where an interrupted session continues.
struct ResumePoint {
  bool complete = false;                 // every planned step is completed
  std::optional<Step> step;              // first planned step not completed (nullopt when complete)
  int measurements_in_step = 0;          // measurements already stored for that step
  std::int64_t last_measurement_id = 0;  // 0 when none
  std::string message;                   // "resume at laser_zeroing (2 measurements already taken)"
};

// Current UTC time as ISO 8601 with milliseconds ("2024-05-01T12:34:56.789Z").
std::string NowUtc();

}  // namespace drillcal::session
