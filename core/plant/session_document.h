#pragma once
// What the plant library holds of one session file (docs/PLANT_LIBRARY.md): the session's row,
// its steps, step events, measurements (images only when asked), results, frames with their
// uncertainty, per-hole rows and audit log, read through core/session and core/quality (the same
// decoding as `drillcal-cli session show` and `export-quality`), and the SHA-256 of exactly that
// content, which makes publishing idempotent.

#include "core/common/result.h"
#include "core/session/session_reader.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace drillcal::plant {

// What a publish includes beyond the always-published content.
struct PublishOptions {
  bool include_images = false;  // the PNG of every measurement that has one (large)
};

// One session as published.
struct SessionDocument {
  std::string uuid;
  std::string source_path;   // the file it was read from (not part of the hash)
  std::string content_hash;  // SHA-256 (64 lower-case hex digits) of content.dump()
  // {"session": {...}, "steps": [...], "step_events": [...], "measurements": [...],
  //  "images": [...], "results": [...], "frames": [...], "holes": [...], "audit": [...],
  //  "counts": {...}, "document": <the session result JSON of core/quality>}: one array per table,
  // one object per row with the table's column names.
  nlohmann::json content;
};

// PNG bytes by measurement id.
using SessionImages = std::map<std::int64_t, std::vector<std::uint8_t>>;

// Builds the document of `contents`, with `images` when `with_images` (images_included is part of
// the content: publishing with images after without is a new content). A result that cannot be
// decoded is the Error of core/quality (kCorrupt).
Result<SessionDocument> BuildSessionDocument(const session::SessionContents& contents,
                                             bool with_images = false,
                                             const SessionImages& images = {});

// Reads `path` (SessionReader: a damaged, foreign or missing file is its Error) and builds its
// document.
Result<SessionDocument> ReadSessionDocument(const std::string& path,
                                            const PublishOptions& options = {});

// SHA-256 of `bytes` as 64 lower-case hex digits (OpenSSL).
std::string Sha256Hex(const std::string& bytes);

}  // namespace drillcal::plant
