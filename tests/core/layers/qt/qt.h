#pragma once

// Test input of core/layers: a core header that includes Qt.
#include <QString>
