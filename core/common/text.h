#pragma once

// DRILLCAL_TEXT("...") marks an English message of the core (a plain sentence or a printf template
// given to Format) as text the operator reads. It expands to the literal itself: the core stays
// English (session files, logs and the plant database hold one language), and `lupdate` collects
// every marked literal into translations/de/core.ts (`ninja update_translations`). The interface
// shows a core message in the chosen language through i18n/core_catalogue.h, which recognises the
// templates inside a formatted message and translates them with their values kept.
#define DRILLCAL_TEXT(literal) literal
