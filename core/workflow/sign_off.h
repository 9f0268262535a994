#pragma once

// The electronic sign-off of a robot write (docs/ROLES.md), as the audit log records it: who
// (the verified user, auth::AuditName), what was written where, and the details a reviewer needs
// (role, target, base, the value written and the one it replaced, the verdict, a gate override).
// Recorded before anything is written; the front ends only ask who signs.
#include "core/auth/roles.h"
#include "core/common/result.h"
#include "core/export/frame_writer.h"
#include "core/session/session_writer.h"
#include "core/workflow/zone_write.h"

#include <vector>

namespace drillcal::workflow {

// The sign-off of writing `preview` (one frame to one base).
Status RecordRobotWriteSignOff(session::SessionWriter& writer, const auth::SignedInUser& signer,
                               const robot_export::WritePreview& preview);

// One sign-off naming every zone, its base and the value written to it.
Status RecordZoneWriteSignOff(session::SessionWriter& writer, const auth::SignedInUser& signer,
                              const std::vector<ZoneWriteLine>& zones);

}  // namespace drillcal::workflow
