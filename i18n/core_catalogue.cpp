#include "i18n/core_catalogue.h"

#include <QHash>
#include <QXmlStreamReader>

#include <algorithm>

namespace drillcal::i18n {
namespace {

constexpr int kMaxDepth = 3;
const QString kOpen = QStringLiteral("\u27E6");
const QString kClose = QStringLiteral("\u27E7");

enum class Category { kInteger, kFloat, kChar, kText };

Category CategoryOf(char kind) {
  switch (kind) {
    case 'd':
    case 'i':
    case 'u':
    case 'o':
    case 'x':
    case 'X':
      return Category::kInteger;
    case 'c':
      return Category::kChar;
    case 's':
      return Category::kText;
    default:
      return Category::kFloat;
  }
}

// One conversion as it stands in the template text: where it starts and ends, its kind and
// whether a width pads it.
struct Spec {
  int begin = 0;
  int end = 0;
  Conversion conversion;
  bool padded = false;
};

Result<std::vector<Spec>> ParseSpecs(const QString& f) {
  std::vector<Spec> out;
  int next = 0;
  bool positional = false, plain = false;
  for (int i = 0; i < f.size(); ++i) {
    if (f[i] != QLatin1Char('%')) continue;
    const int begin = i++;
    if (i < f.size() && f[i] == QLatin1Char('%')) continue;
    Spec s;
    s.begin = begin;
    int j = i;
    while (j < f.size() && f[j].isDigit()) ++j;
    int argument = 0;
    if (j > i && j < f.size() && f[j] == QLatin1Char('$')) {
      argument = f.mid(i, j - i).toInt();
      i = j + 1;
      positional = true;
    } else {
      plain = true;
    }
    if (positional && plain)
      return Error(ErrorCode::kInvalidArgument,
                   "\"" + f.toStdString() +
                       "\" mixes numbered (%1$s) and plain (%s) conversions; use one kind");
    // No ' ' flag: "50 % share" in a plain message is not a conversion.
    while (i < f.size() && QStringLiteral("-+#0").contains(f[i])) ++i;
    const int width_begin = i;
    while (i < f.size() && f[i].isDigit()) ++i;
    s.padded = i > width_begin;
    if (i < f.size() && f[i] == QLatin1Char('.')) {
      ++i;
      while (i < f.size() && f[i].isDigit()) ++i;
    }
    if (i < f.size() && f[i] == QLatin1Char('*'))
      return Error(ErrorCode::kInvalidArgument,
                   "\"" + f.toStdString() + "\": a '*' width or precision is not supported");
    while (i < f.size() && QStringLiteral("hlzjtL").contains(f[i])) ++i;
    if (i >= f.size() || !QStringLiteral("diouxXeEfFgGaAcs").contains(f[i]))
      return Error(ErrorCode::kInvalidArgument,
                   "\"" + f.toStdString() + "\": unknown conversion \"" +
                       f.mid(begin, i - begin + 1).toStdString() + "\"");
    s.conversion.kind = f[i].toLatin1();
    s.conversion.argument = argument > 0 ? argument : ++next;
    s.end = i + 1;
    out.push_back(s);
  }
  return out;
}

// The text a conversion printed, as a capturing group. A %s takes as little as it can before the
// text that follows it, never across the "; " that joins two messages; first in a template it is
// one word (an id), last it runs to the end of the sentence (";" or the end).
QString GroupFor(const Spec& s, bool first, bool last) {
  const QString pad = s.padded ? QStringLiteral(" *") : QString();
  switch (CategoryOf(s.conversion.kind)) {
    case Category::kInteger:
      if (s.conversion.kind == 'x' || s.conversion.kind == 'X')
        return QStringLiteral("(%1[0-9a-fA-F]+)").arg(pad);
      return QStringLiteral("(%1[-+]?\\d+)").arg(pad);
    case Category::kFloat:
      return QStringLiteral(
                 "(%1[-+]?(?:(?:\\d+(?:\\.\\d*)?|\\.\\d+)(?:[eE][-+]?\\d+)?|(?i:nan|inf)))")
          .arg(pad);
    case Category::kChar:
      return QStringLiteral("(.)");
    case Category::kText:
      if (first) return QStringLiteral("([^\\s;:,]+)");
      if (last) return QStringLiteral("(.+?)(?=;|\\n|$)");
      return QStringLiteral("([^;\\n]+?)");
  }
  return QStringLiteral("(.+?)");
}

bool IsWordChar(QChar c) { return c.isLetterOrNumber() || c == QLatin1Char('_'); }

QString Unescape(const QString& literal) {
  QString out = literal;
  out.replace(QStringLiteral("%%"), QStringLiteral("%"));
  return out;
}

}  // namespace

Result<std::vector<Conversion>> ParseConversions(const QString& format) {
  auto specs = ParseSpecs(format);
  if (!specs) return specs.error();
  std::vector<Conversion> out;
  for (const Spec& s : *specs) out.push_back(s.conversion);
  return out;
}

Status CheckSameArguments(const QString& source, const QString& translation) {
  auto a = ParseConversions(source);
  if (!a) return a.error();
  auto b = ParseConversions(translation);
  if (!b) return b.error();
  auto describe = [](const std::vector<Conversion>& cs) {
    std::vector<std::pair<int, Category>> out;
    for (const Conversion& c : cs) out.emplace_back(c.argument, CategoryOf(c.kind));
    std::sort(out.begin(), out.end());
    return out;
  };
  if (describe(*a) != describe(*b))
    return Error(ErrorCode::kInvalidArgument,
                 "the translation \"" + translation.toStdString() + "\" does not take the " +
                     std::to_string(a->size()) + " value(s) of \"" + source.toStdString() +
                     "\" in compatible conversions (each value once, numbers as numbers)");
  return Ok{};
}

Status CoreCatalogue::Add(const QString& source, const QString& translation) {
  if (source.isEmpty()) return Error(ErrorCode::kInvalidArgument, "an empty template");
  auto specs = ParseSpecs(source);
  Entry e;
  e.source = source;
  e.translation = translation;
  if (!specs) {
    // Not a printf template ("share %"): a plain message, shown as it is written.
    e.plain = true;
    specs = std::vector<Spec>{};
  } else if (auto same = CheckSameArguments(source, translation); !same) {
    return same.error();
  }
  for (const Spec& s : *specs) e.conversions.push_back(s.conversion);
  // The pattern: literal pieces escaped, each conversion its group, word boundaries at the ends.
  QString re;
  int pos = 0;
  for (std::size_t k = 0; k < specs->size(); ++k) {
    const Spec& s = (*specs)[k];
    const QString literal = Unescape(source.mid(pos, s.begin - pos));
    if (literal.size() > e.anchor.size()) e.anchor = literal;
    e.literal_length += static_cast<int>(literal.trimmed().size());
    re += QRegularExpression::escape(literal);
    re += GroupFor(s, s.begin == 0, s.end == source.size());
    pos = s.end;
  }
  const QString tail = e.plain ? source.mid(pos) : Unescape(source.mid(pos));
  if (tail.size() > e.anchor.size()) e.anchor = tail;
  e.literal_length += static_cast<int>(tail.trimmed().size());
  re += QRegularExpression::escape(tail);
  if (IsWordChar(source.front())) re.prepend(QStringLiteral("(?<![\\w])"));
  if (IsWordChar(source.back())) re.append(QStringLiteral("(?![\\w])"));
  // A short or one-word template ("red", "%s mm") is translated only as a whole message: inside a
  // sentence it would match too much.
  const bool sentence = source.contains(QLatin1Char(' ')) || !e.conversions.empty();
  // With values the pattern is specific enough from 3 letters ("Step %d: %s").
  if (sentence && (e.literal_length >= 6 || (!e.conversions.empty() && e.literal_length >= 3))) {
    e.pattern = QRegularExpression(re, QRegularExpression::UseUnicodePropertiesOption);
    if (!e.pattern.isValid())
      return Error(ErrorCode::kInvalidArgument, "template \"" + source.toStdString() +
                                                    "\": " + e.pattern.errorString().toStdString());
  }
  if (e.conversions.empty() && !whole_.contains(source)) whole_.insert(source, translation);
  entries_.push_back(std::move(e));
  Sort();
  return Ok{};
}

void CoreCatalogue::Sort() {
  std::stable_sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
    return a.literal_length > b.literal_length;
  });
}

Result<CoreCatalogue> CoreCatalogue::FromTs(const QByteArray& ts) {
  CoreCatalogue out;
  QXmlStreamReader xml(ts);
  QString source, translation;
  bool finished = false, in_message = false;
  std::vector<std::string> refused;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement()) {
      if (xml.name() == QLatin1String("message")) {
        in_message = true;
        source.clear();
        translation.clear();
        finished = false;
      } else if (in_message && xml.name() == QLatin1String("source")) {
        source = xml.readElementText();
      } else if (in_message && xml.name() == QLatin1String("translation")) {
        const auto type = xml.attributes().value(QLatin1String("type"));
        finished = type.isEmpty();
        translation = xml.readElementText();
      }
    } else if (xml.isEndElement() && xml.name() == QLatin1String("message")) {
      in_message = false;
      if (finished && !translation.isEmpty() && !source.isEmpty()) {
        if (auto added = out.Add(source, translation); !added)
          refused.push_back(added.error().message);
      }
    }
  }
  if (xml.hasError())
    return Error(ErrorCode::kParse, "translation file, line " + std::to_string(xml.lineNumber()) +
                                        ": " + xml.errorString().toStdString());
  if (!refused.empty())
    return Error(
        ErrorCode::kInvalidArgument,
        std::to_string(refused.size()) + " translation(s) refused; the first: " + refused.front());
  return out;
}

void CoreCatalogue::Merge(const CoreCatalogue& other) {
  entries_.insert(entries_.end(), other.entries_.begin(), other.entries_.end());
  for (auto it = other.whole_.constBegin(); it != other.whole_.constEnd(); ++it)
    if (!whole_.contains(it.key())) whole_.insert(it.key(), it.value());
  Sort();
}

CoreCatalogue CoreCatalogue::Pseudo(const CoreCatalogue& templates) {
  CoreCatalogue out = templates;
  for (Entry& e : out.entries_) e.translation = e.source;
  for (auto it = out.whole_.begin(); it != out.whole_.end(); ++it) it.value() = it.key();
  out.pseudo_ = true;
  return out;
}

CoreCatalogue::Translated CoreCatalogue::Fill(const Entry& e, const QRegularExpressionMatch& m,
                                              int depth, Memo& memo) const {
  // Captured values by argument number (the source's conversions are numbered 1..n in order or
  // by their "%n$").
  if (e.plain) return {pseudo_ ? kOpen + e.translation + kClose : e.translation, e.literal_length};
  int covered = e.literal_length;
  QHash<int, QString> value;
  for (std::size_t k = 0; k < e.conversions.size(); ++k) {
    QString v = m.captured(static_cast<int>(k) + 1);
    if (e.conversions[k].kind == 's') {
      const Translated inner = Best(v, depth + 1, true, memo);
      v = inner.text;
      covered += inner.covered;
    }
    value.insert(e.conversions[k].argument, v);
  }
  // The pseudo language marks the template's own words only: a value (a name, a number, a text
  // no template covers) stands outside the markers, so an untranslated one is seen.
  auto words = [this](const QString& literal) {
    return pseudo_ && !literal.isEmpty() ? kOpen + literal + kClose : literal;
  };
  auto specs = ParseSpecs(e.translation);
  QString out;
  int pos = 0;
  if (specs) {
    for (const Spec& s : *specs) {
      out += words(Unescape(e.translation.mid(pos, s.begin - pos)));
      out += value.value(s.conversion.argument);
      pos = s.end;
    }
  }
  out += words(Unescape(e.translation.mid(pos)));
  return {out, covered};
}

QString CoreCatalogue::Translate(const std::string& english) const {
  return Translate(QString::fromStdString(english));
}

QString CoreCatalogue::Translate(const QString& english) const {
  if (entries_.empty() || english.isEmpty()) return english;
  Memo memo;
  for (const Entry& e : entries_)
    if (!e.pattern.pattern().isEmpty() && english.contains(e.anchor)) memo.shortlist.push_back(&e);
  return Best(english, 0, true, memo).text;
}

CoreCatalogue::Translated CoreCatalogue::Best(const QString& piece, int depth, bool whole,
                                              Memo& memo) const {
  if (piece.isEmpty() || depth > kMaxDepth) return {piece, 0};
  // A one-word or short template is translated only as a message of its own.
  if (whole) {
    if (auto it = whole_.constFind(piece); it != whole_.constEnd())
      return {pseudo_ ? kOpen + *it + kClose : *it, static_cast<int>(piece.size())};
  }
  const QString key =
      QString::number(depth) + (whole ? QLatin1Char('w') : QLatin1Char('p')) + piece;
  if (auto it = memo.best.constFind(key); it != memo.best.constEnd()) return *it;
  // Every template found in the piece, the longest matches first; the few longest are tried.
  struct Candidate {
    const Entry* entry;
    QRegularExpressionMatch match;
  };
  std::vector<Candidate> candidates;
  for (const Entry* e : memo.shortlist) {
    if (!piece.contains(e->anchor)) continue;
    auto it = e->pattern.globalMatch(piece);
    while (it.hasNext()) {
      const auto m = it.next();
      if (m.capturedLength() > 0) candidates.push_back({e, m});
    }
  }
  Translated best{piece, 0};
  if (candidates.empty()) {
    memo.best.insert(key, best);
    return best;
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) {
                     if (a.match.capturedLength() != b.match.capturedLength())
                       return a.match.capturedLength() > b.match.capturedLength();
                     return a.entry->literal_length > b.entry->literal_length;
                   });
  constexpr std::size_t kTried = 6;
  if (candidates.size() > kTried) candidates.resize(kTried);
  // The one whose translation, with the pieces beside it translated too, covers the most words
  // ("datum hole %s: camera over its expected position" and the motion after it, not "datum hole
  // %s: %s" around an uncovered rest); on a tie the longer match (the first).
  for (const Candidate& c : candidates) {
    const Translated left = Best(piece.left(c.match.capturedStart()), depth, false, memo);
    const Translated mid = Fill(*c.entry, c.match, depth, memo);
    const Translated right = Best(piece.mid(c.match.capturedEnd()), depth, false, memo);
    const int covered = left.covered + mid.covered + right.covered;
    if (covered > best.covered) best = {left.text + mid.text + right.text, covered};
  }
  memo.best.insert(key, best);
  return best;
}

}  // namespace drillcal::i18n
