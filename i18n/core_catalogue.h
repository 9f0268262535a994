#pragma once

// The translation of the core's English messages (docs/TRANSLATION.md). The core formats its
// messages in English (core/common/text.h marks the templates); a message the operator reads is a
// formatted template ("datum hole %s: capture %d of %d"), often several joined ("...; check ...").
// A CoreCatalogue holds each template with its translation, finds the templates inside a message
// (longest first, values captured by their printf conversion) and puts the captured values into the
// translated template, so "datum hole B4: capture 2 of 3" reads "Bezugsbohrung B4: Aufnahme 2 von
// 3". A captured %s value is translated in turn (a reason inside a message). Text no template
// matches stays as it is.
#include "core/common/result.h"

#include <QHash>
#include <QRegularExpression>
#include <QString>

#include <string>
#include <vector>

namespace drillcal::i18n {

// One printf conversion of a template: its conversion character ('s', 'd', 'f', ...) and the
// argument it takes (1-based; "%2$s" names it, otherwise the next one).
struct Conversion {
  char kind = 's';
  int argument = 0;
};

// The conversions of a printf template in their order, or an error naming the bad one
// ("%q" unknown, "%*d" not supported, a positional and a plain conversion mixed).
Result<std::vector<Conversion>> ParseConversions(const QString& format);

// Whether `translation` takes the same arguments as `source` with compatible conversions (each
// argument once, a number stays a number, a text a text), else the difference in words.
Status CheckSameArguments(const QString& source, const QString& translation);

class CoreCatalogue {
 public:
  // Adds a template and its translation. A template whose translation does not take the same
  // arguments is refused with the reason (it would put a value in the wrong place).
  Status Add(const QString& source, const QString& translation);

  // Reads every finished translation of a Qt Linguist .ts document (any context); unfinished,
  // vanished and obsolete messages are skipped. Errors name the line of malformed XML.
  static Result<CoreCatalogue> FromTs(const QByteArray& ts);
  // Adds every entry of `other` (a second .ts file of the same language).
  void Merge(const CoreCatalogue& other);

  // A catalogue that "translates" every template to itself between the markers ⟦ and ⟧: the tests
  // use it to find text that no template covers (everything outside the markers).
  static CoreCatalogue Pseudo(const CoreCatalogue& templates);

  // `english` with every template found in it translated; unchanged where none matches.
  QString Translate(const std::string& english) const;
  QString Translate(const QString& english) const;

  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }

 private:
  struct Entry {
    QString source;
    QString translation;
    std::vector<Conversion> conversions;
    QRegularExpression pattern;  // empty for a template matched only as the whole message
    int literal_length = 0;
    bool plain = false;  // not a printf template: matched and shown as written
    QString anchor;      // the longest literal piece: a message without it cannot match
  };
  // A piece of a message translated, and how many of its characters templates' own words cover.
  struct Translated {
    QString text;
    int covered = 0;
  };
  // What one Translate call keeps: the templates whose longest literal piece occurs in the
  // message (every piece looked at is part of it, so no other template can match one), and each
  // piece's best translation once found.
  struct Memo {
    std::vector<const Entry*> shortlist;
    QHash<QString, Translated> best;
  };
  // The translation of `piece` that covers the most template words: every template match found
  // in it is tried with the pieces left and right of it translated in turn (`whole`: `piece` is a
  // message of its own, so a one-word template may match it).
  Translated Best(const QString& piece, int depth, bool whole, Memo& memo) const;
  Translated Fill(const Entry& e, const QRegularExpressionMatch& m, int depth, Memo& memo) const;
  void Sort();

  std::vector<Entry> entries_;
  QHash<QString, QString> whole_;  // templates without values, matched only as a whole message
  bool pseudo_ = false;
};

}  // namespace drillcal::i18n
