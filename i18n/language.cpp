#include "i18n/language.h"

#include "i18n/core_catalogue.h"
#include <QCoreApplication>
#include <QFile>
#include <QLibraryInfo>
#include <QRegularExpression>
#include <QTranslator>

#include <cstring>
#include <memory>

namespace drillcal::i18n {
namespace {

// The Qt Linguist areas of drillcal's own texts (translations/<code>/<area>.ts).
const char* const kAreas[] = {"ui_main", "ui_wizard", "ui_review", "report"};

const QString kOpen = QStringLiteral("\u27E6");
const QString kClose = QStringLiteral("\u27E7");

// The pseudo language: the source text itself, marked.
class PseudoTranslator : public QTranslator {
 public:
  QString translate(const char* context, const char* source, const char* disambiguation,
                    int n) const override {
    (void)context;
    (void)disambiguation;
    (void)n;
    if (source == nullptr || *source == '\0') return {};
    // The words are marked, the placeholders (%1, %L2, %n) not: a value put in by arg() stands
    // outside the markers, so an untranslated one is seen.
    static const QRegularExpression placeholder(QStringLiteral("%(?:L?\\d{1,2}|n)"));
    const QString text = QString::fromUtf8(source);
    QString out;
    int pos = 0;
    auto it = placeholder.globalMatch(text);
    while (it.hasNext()) {
      const auto m = it.next();
      if (m.capturedStart() > pos) out += kOpen + text.mid(pos, m.capturedStart() - pos) + kClose;
      out += m.captured(0);
      pos = static_cast<int>(m.capturedEnd());
    }
    if (pos < text.size()) out += kOpen + text.mid(pos) + kClose;
    return out;
  }
  bool isEmpty() const override { return false; }
};

// A .qm file whose contexts are the class names lupdate saw ("ExportPage"), while tr() asks with
// the qualified name ("drillcal::ui::ExportPage"): lupdate's parser does not read C++17 nested
// namespace definitions. The qualified context is tried first, then its last name.
class ClassContextTranslator : public QTranslator {
 public:
  QString translate(const char* context, const char* source, const char* disambiguation,
                    int n) const override {
    QString out = QTranslator::translate(context, source, disambiguation, n);
    if (!out.isNull() || context == nullptr) return out;
    const char* last = std::strrchr(context, ':');
    if (last == nullptr) return out;
    return QTranslator::translate(last + 1, source, disambiguation, n);
  }
};

struct QtTemplates {
  const char* context;
  std::vector<const char*> templates;
};

struct State {
  QString code = QStringLiteral("en");
  std::vector<std::unique_ptr<QTranslator>> translators;
  CoreCatalogue catalogue;
};

State& Current() {
  static State s;
  return s;
}

std::vector<QtTemplates>& Registered() {
  static std::vector<QtTemplates> all;
  return all;
}

// The registered Qt templates into the catalogue, in the installed language: as written in the
// pseudo language (its catalogue marks them), else as the translators give them. A translation
// that does not take the template's values is left out (the English text is shown instead).
void AddTranslated(CoreCatalogue& catalogue, const QString& code, const QtTemplates& r) {
  if (code == QLatin1String("en")) return;
  for (const char* t : r.templates) {
    const QString source = QString::fromUtf8(t);
    const QString translation =
        code == QLatin1String(kPseudoLanguage) ? source : QCoreApplication::translate(r.context, t);
    if (translation != source || code == QLatin1String(kPseudoLanguage))
      (void)catalogue.Add(source, translation);
  }
}

// The catalogue of the plain C++ messages: the core's and devices' (core_<code>.ts) and the
// report content's (report_content_<code>.ts).
Result<CoreCatalogue> LoadCatalogue(const QString& code) {
  CoreCatalogue out;
  for (const char* area : {"core", "report_content"}) {
    const QString path = QStringLiteral(":/i18n/%1_%2.ts").arg(QLatin1String(area), code);
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
      return Error(ErrorCode::kNotFound, "the messages' translation " + path.toStdString() +
                                             " is not built into this program");
    auto part = CoreCatalogue::FromTs(f.readAll());
    if (!part) return Error(part.error().code, path.toStdString() + ": " + part.error().message);
    out.Merge(*part);
  }
  return out;
}

}  // namespace

const std::vector<Language>& Languages() {
  static const std::vector<Language> all{{QStringLiteral("en"), QStringLiteral("English")},
                                         {QStringLiteral("de"), QStringLiteral("Deutsch")}};
  return all;
}

bool IsKnownLanguage(const QString& code) {
  for (const Language& l : Languages())
    if (l.code == code) return true;
  return false;
}

Status SetLanguage(const QString& requested) {
  const QString code = requested.isEmpty() ? QStringLiteral("en") : requested;
  State next;
  next.code = code;
  if (code == QLatin1String(kPseudoLanguage)) {
    next.translators.push_back(std::make_unique<PseudoTranslator>());
    // The pseudo catalogue marks every core template the German one knows.
    auto templates = LoadCatalogue(QStringLiteral("de"));
    if (!templates) return templates.error();
    next.catalogue = CoreCatalogue::Pseudo(*templates);
  } else if (code != QLatin1String("en")) {
    if (!IsKnownLanguage(code))
      return Error(ErrorCode::kInvalidArgument,
                   "unknown language \"" + code.toStdString() + "\" (known: en, de)");
    // Qt's own texts (dialog buttons, context menus) from Debian's qt6-translations-l10n.
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(QStringLiteral("qtbase_") + code,
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
      next.translators.push_back(std::move(qt));
    for (const char* area : kAreas) {
      auto t = std::make_unique<ClassContextTranslator>();
      const QString file = QStringLiteral(":/i18n/%1_%2.qm").arg(QLatin1String(area), code);
      if (!t->load(file))
        return Error(ErrorCode::kNotFound,
                     "the translation " + file.toStdString() + " is not built into this program");
      next.translators.push_back(std::move(t));
    }
    auto catalogue = LoadCatalogue(code);
    if (!catalogue) return catalogue.error();
    next.catalogue = std::move(*catalogue);
  }
  State& s = Current();
  for (auto& t : s.translators) QCoreApplication::removeTranslator(t.get());
  s = std::move(next);
  for (auto& t : s.translators) QCoreApplication::installTranslator(t.get());
  for (const QtTemplates& r : Registered()) AddTranslated(s.catalogue, s.code, r);
  return Ok{};
}

QString CurrentLanguage() { return Current().code; }

void AddQtTemplates(const char* context, const std::vector<const char*>& templates) {
  Registered().push_back({context, templates});
  AddTranslated(Current().catalogue, Current().code, Registered().back());
}

QString CoreText(const std::string& english) { return CoreText(QString::fromStdString(english)); }

QString CoreText(const QString& english) {
  const State& s = Current();
  if (s.catalogue.empty()) return english;
  return s.catalogue.Translate(english);
}

QStringList UncoveredWords(const QString& text) {
  // Drop everything between the markers (they nest: a value inside a translated template).
  QString outside;
  int depth = 0;
  for (const QChar c : text) {
    if (c == kOpen[0]) {
      ++depth;
      outside += QLatin1Char(' ');
    } else if (c == kClose[0]) {
      depth = std::max(0, depth - 1);
      outside += QLatin1Char(' ');
    } else if (depth == 0) {
      outside += c;
    }
  }
  static const QRegularExpression word(QStringLiteral("[\\p{L}][\\p{L}'-]*"),
                                       QRegularExpression::UseUnicodePropertiesOption);
  static const QRegularExpression path(
      QStringLiteral("[/~][^\\s]*|\\S+\\.(?:json|db|pdf|csv|png|ts|drillcal)\\b"));
  outside.replace(path, QStringLiteral(" "));
  // Identifiers (drillcal_base1, base_detection) and numbers (1.39e-05) are data, not words.
  static const QRegularExpression data(
      QStringLiteral("\\S*_\\S*|[-+]?(?:\\d+(?:\\.\\d*)?|\\.\\d+)(?:[eE][-+]?\\d+)?"));
  outside.replace(data, QStringLiteral(" "));
  static const QStringList units{
      QStringLiteral("mm"), QStringLiteral("px"),  QStringLiteral("deg"), QStringLiteral("ms"),
      QStringLiteral("s"),  QStringLiteral("fps"), QStringLiteral("µm"),  QStringLiteral("sigma"),
      QStringLiteral("x"),  QStringLiteral("e")};
  QStringList out;
  auto it = word.globalMatch(outside);
  while (it.hasNext()) {
    const QString w = it.next().captured(0);
    if (units.contains(w)) continue;
    if (w.size() == 1) continue;     // a hole or axis letter
    if (w == w.toUpper()) continue;  // KUKA, ABB, TCP, RMS
    const QChar first = w[0];
    const bool id_like = first.isUpper() && w.size() <= 3;  // "Wp", hole ids
    if (id_like) continue;
    out << w;
  }
  return out;
}

}  // namespace drillcal::i18n
