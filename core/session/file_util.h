#pragma once

// Small file-system helpers of core/session (internal).

#include "core/common/result.h"

#include <string>

namespace drillcal::session {

// Renames `from` to `to`, failing (and leaving both alone) when `to` exists; then syncs the
// directory so the rename survives a power cut.
Status RenameNoReplace(const std::string& from, const std::string& to);

// Removes a file and its SQLite side files (-wal, -shm, -journal) if present.
void RemoveWithSideFiles(const std::string& path);

// A new random session id (UUID version 4 text form).
std::string NewUuid();

}  // namespace drillcal::session
