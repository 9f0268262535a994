// Helper of the crash-safety test: opens (or creates) a session and writes measurements in a loop,
// the way the wizard does, until it is killed. After each call that returned Ok it prints one line
// on stdout (unbuffered), so the test knows what was acknowledged as committed:
//   "M <id> <seq>"  measurement <id> with payload seq <seq> (and a PNG whose pixels are seq % 251)
//   "S <step> <completed 0|1>"  step marker
//   "A <id>"        audit entry
// Usage: session_crash_writer FILE SEED
#include "core/session/session_writer.h"
#include "tests/core/session/tiny_png.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

namespace {

void Say(const std::string& line) {
  const std::string l = line + "\n";
  if (::write(1, l.data(), l.size()) < 0) std::_Exit(4);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace drillcal::session;
  if (argc != 3) {
    std::fprintf(stderr, "usage: session_crash_writer FILE SEED\n");
    return 2;
  }
  const std::string path = argv[1];
  std::mt19937 rng(static_cast<unsigned>(std::strtoul(argv[2], nullptr, 10)));
  std::unique_ptr<SessionWriter> w;
  if (std::filesystem::exists(path)) {
    auto opened = SessionWriter::Open(path);
    if (!opened) {
      std::fprintf(stderr, "open failed: %s\n", opened.error().message.c_str());
      return 3;
    }
    w = std::move(*opened);
  } else {
    SessionMetadata meta;
    meta.cell = "crash cell";
    meta.workpiece = "crash piece";
    meta.operator_name = "crash test";
    auto created = SessionWriter::Create(path, meta);
    if (!created) {
      std::fprintf(stderr, "create failed: %s\n", created.error().message.c_str());
      return 3;
    }
    w = std::move(*created);
  }
  auto rp = w->Resume();
  if (!rp) return 3;
  std::int64_t seq = rp->last_measurement_id;  // continues the numbering of earlier runs
  Say("O " + std::to_string(seq));
  std::string pad(static_cast<std::size_t>(rng() % 3000),
                  'x');  // vary record sizes (page overflow)
  while (true) {
    auto where = w->Resume();
    if (!where) return 3;
    Step step = where->step.value_or(Step::kBaseDetection);
    if (where->complete) {
      if (!w->MarkStepStarted(Step::kBaseDetection, "crash test").ok()) return 3;
      Say(std::string("S ") + StepName(Step::kBaseDetection) + " 0");
      continue;
    }
    ++seq;
    const auto png = drillcal::session::test::TinyGreyPng(32, 24 + static_cast<int>(rng() % 16),
                                                          static_cast<std::uint8_t>(seq % 251));
    nlohmann::json payload = {
        {"seq", seq}, {"value_mm", static_cast<double>(seq) / 3.0}, {"pad", pad}};
    auto id = w->AddMeasurement(step, "crash_sample", payload, png);
    if (!id) {
      std::fprintf(stderr, "write failed: %s\n", id.error().message.c_str());
      return 3;
    }
    Say("M " + std::to_string(*id) + " " + std::to_string(seq));
    if (where->measurements_in_step + 1 >= 4) {
      if (!w->MarkStepCompleted(step, "crash test").ok()) return 3;
      Say(std::string("S ") + StepName(step) + " 1");
    }
    if (seq % 7 == 0) {
      auto a = w->Audit("crash test", step, "sample " + std::to_string(seq));
      if (!a) return 3;
      Say("A " + std::to_string(*a));
    }
  }
}
