#pragma once

// The interface language (docs/TRANSLATION.md): English (the source language), German, and the
// tests' pseudo language. One call installs it for the whole process: Qt's own texts (qtbase),
// drillcal's screens and report (Qt Linguist .qm files built from translations/de/*.ts) and the
// catalogue of the core's messages (i18n/core_catalogue.h). Install it before the first window is
// built; the Settings change takes effect at the next start.
#include "core/common/result.h"

#include <QString>
#include <QStringList>

#include <string>
#include <vector>

namespace drillcal::i18n {

struct Language {
  QString code;  // "en", "de"
  QString name;  // in its own language: "English", "Deutsch"
};

// The languages drillcal speaks, English first.
const std::vector<Language>& Languages();

// Whether `code` is one of Languages() ("en", "de").
bool IsKnownLanguage(const QString& code);

// The pseudo language of the tests: every translated text between the markers ⟦ and ⟧, so text
// that is not translated stands outside them.
inline constexpr const char* kPseudoLanguage = "pseudo";

// Installs `code` ("en", "de", "pseudo"; empty is English). An unknown code, or a translation that
// cannot be loaded, is an error naming it; the previous language then stays.
Status SetLanguage(const QString& code);

// The code installed by SetLanguage ("en" before any call).
QString CurrentLanguage();

// Adds the printf templates of a Qt layer that formats English messages like the core (the
// wizard's worker: its Errors are recorded in the session) to the catalogue CoreText uses,
// translated by the installed Qt translators under `context`; they stay through later
// SetLanguage calls. Call it from the GUI thread before the messages are shown.
void AddQtTemplates(const char* context, const std::vector<const char*>& templates);

// A core or device message (English, as the core formats it) in the current language.
QString CoreText(const std::string& english);
QString CoreText(const QString& english);

// For the pseudo language: the words of `text` outside the markers that a translation should
// have covered (words of letters; numbers, units, hole ids like "B4", names in capitals like
// "KUKA" and file paths do not count).
QStringList UncoveredWords(const QString& text);

}  // namespace drillcal::i18n
