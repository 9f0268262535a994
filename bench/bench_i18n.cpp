// bench_i18n: what showing a core message in German costs (docs/TRANSLATION.md, "Cost").
// i18n::CoreText finds the core's templates inside an English message (i18n/core_catalogue.h);
// the screens call it for every status line and the report for every table cell. This program
// times it on messages as the core formats them (one template, templates joined with "; ", a
// reason inside a template, text no template covers, a number), against two baselines run in the
// same process: Qt's own lookup of a screen text (QCoreApplication::translate of a .qm entry) and
// a plain copy of the message. Prints the time per message and the ratios.
//
//   build/bin/bench_i18n [--repeat N] [--language de|pseudo]
#include "bench/bench_stats.h"
#include "i18n/language.h"
#include <QCoreApplication>
#include <QElapsedTimer>

#include <cstdio>
#include <string>
#include <vector>

namespace drillcal::bench {
namespace {

struct Sample {
  const char* kind;
  std::string message;
};

const std::vector<Sample>& Samples() {
  static const std::vector<Sample> s{
      {"one template", "datum hole B4: capture 2 of 3, down to the centred pose"},
      {"joined",
       "datum hole B4: centre the camera on it (0.42 mm); datum hole B5 was lost while "
       "centring the camera on it"},
      {"reason inside", "surface normal at B2: laser probe 3 of 4, 12 mm from the hole"},
      {"motion",
       "datum hole P1: camera over its expected position: up to the clearance height "
       "(100 mm above the higher end)"},
      {"not covered", "the quick brown fox jumps over the lazy dog near cell 7"},
      {"a number", "0.0123"},
      {"empty", ""},
  };
  return s;
}

// Nanoseconds per call of `f` over `repeat` rounds of every sample (best of 5 runs).
template <typename F>
double NsPerCall(int repeat, const std::vector<std::string>& messages, F&& f) {
  double best = 1e300;
  volatile qsizetype sink = 0;
  for (int run = 0; run < 5; ++run) {
    QElapsedTimer t;
    t.start();
    for (int r = 0; r < repeat; ++r)
      for (const std::string& m : messages) sink = sink + f(m);
    const double ns = static_cast<double>(t.nsecsElapsed()) /
                      (static_cast<double>(repeat) * static_cast<double>(messages.size()));
    best = std::min(best, ns);
  }
  return best;
}

int Run(int argc, char** argv) {
  int repeat = 2000;
  std::string language = "de";
  CLI::App app{"The cost of translating the core's messages (i18n::CoreText)", "bench_i18n"};
  app.add_option("--repeat", repeat, "rounds over the samples per timing")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--language", language, "the language installed")
      ->check(CLI::IsMember({"de", "pseudo"}));
  if (auto code = ParseBenchArgs(app, argc, argv)) return *code;

  QCoreApplication qapp(argc, argv);
  if (const Status s = i18n::SetLanguage(QString::fromStdString(language)); !s.ok()) {
    std::fprintf(stderr, "bench_i18n: %s\n", s.error().message.c_str());
    return 2;
  }
  // The baselines: a screen text through Qt's translators, and a copy of the message.
  const auto qt_lookup = [](const std::string&) {
    return QCoreApplication::translate("drillcal::ui::Wizard",
                                       "Connecting the cell and creating the session...")
        .size();
  };
  const auto copy = [](const std::string& m) { return QString::fromStdString(m).size(); };
  const auto core_text = [](const std::string& m) { return i18n::CoreText(m).size(); };

  std::printf("bench_i18n: language %s, %d rounds, best of 5\n", language.c_str(), repeat);
  std::printf("%-16s %12s %12s %12s %10s %10s  %s\n", "message", "CoreText ns", "Qt tr ns",
              "copy ns", "/Qt tr", "/copy", "German");
  std::vector<std::string> all;
  for (const Sample& s : Samples()) {
    const std::vector<std::string> one{s.message};
    const double c = NsPerCall(repeat, one, core_text);
    const double q = NsPerCall(repeat, one, qt_lookup);
    const double p = NsPerCall(repeat, one, copy);
    std::printf("%-16s %12.0f %12.0f %12.0f %10.1f %10.1f  %s\n", s.kind, c, q, p, c / q, c / p,
                i18n::CoreText(s.message).left(110).toStdString().c_str());
    all.push_back(s.message);
  }
  const double c = NsPerCall(repeat, all, core_text);
  const double q = NsPerCall(repeat, all, qt_lookup);
  const double p = NsPerCall(repeat, all, copy);
  std::printf("%-16s %12.0f %12.0f %12.0f %10.1f %10.1f\n", "all (mean)", c, q, p, c / q, c / p);
  std::printf("A report of 500 table cells: %.1f ms in CoreText\n", c * 500 / 1e6);
  return 0;
}

}  // namespace
}  // namespace drillcal::bench

int main(int argc, char** argv) { return drillcal::bench::Run(argc, argv); }
