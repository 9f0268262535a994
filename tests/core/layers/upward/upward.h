#pragma once

// Test input of core/layers: a geometry header that includes the session layer above it.
#include "core/common/result.h"
#include "core/session/session_writer.h"
