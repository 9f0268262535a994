#include "ui/gui_stall_probe.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace drillcal::ui {

namespace {
QByteArray& CurrentCallName() {
  static QByteArray name;
  return name;
}
}  // namespace

void NoteGuiCallName(const QByteArray& name) { CurrentCallName() = name; }

QByteArray TakeGuiCallName() {
  QByteArray name;
  std::swap(name, CurrentCallName());
  return name;
}

QString StallReport::Text() const {
  return QStringLiteral(
             "p50 %1 ms, p99 %2 ms, max %3 ms; %4 stalls over 16 ms (%5 % of %6 s, %7 ticks)")
      .arg(p50_ms, 0, 'f', 1)
      .arg(p99_ms, 0, 'f', 1)
      .arg(max_ms, 0, 'f', 1)
      .arg(over_16ms)
      .arg(100.0 * share_over_16ms, 0, 'f', 1)
      .arg(seconds, 0, 'f', 1)
      .arg(ticks);
}

StallReport SummariseStalls(std::vector<double> stalls_ms, double seconds) {
  StallReport r;
  r.ticks = static_cast<int>(stalls_ms.size());
  r.seconds = seconds;
  if (stalls_ms.empty()) return r;
  std::sort(stalls_ms.begin(), stalls_ms.end());
  // Nearest-rank percentile: the smallest value with at least q of the ticks at or below it.
  const auto rank = [&](double q) {
    const auto n = stalls_ms.size();
    const auto k = static_cast<std::size_t>(std::ceil(q * double(n)));
    return stalls_ms[std::clamp<std::size_t>(k, 1, n) - 1];
  };
  r.p50_ms = rank(0.50);
  r.p99_ms = rank(0.99);
  r.max_ms = stalls_ms.back();
  double long_ms = 0;
  for (const double s : stalls_ms)
    if (s > 16.0) {
      ++r.over_16ms;
      long_ms += s;
    }
  r.share_over_16ms = seconds > 0 ? long_ms / (1000.0 * seconds) : 0;
  return r;
}

GuiStallProbe::GuiStallProbe(int period_ms, QObject* parent)
    : QObject(parent), period_ms_(std::max(1, period_ms)) {
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(period_ms_);
  connect(&timer_, &QTimer::timeout, this, &GuiStallProbe::Tick);
}

void GuiStallProbe::start() {
  stalls_ms_.clear();
  phases_ = {Phase{QStringLiteral("step 1"), 0, 0}};
  running_ = true;
  clock_.start();
  since_start_.start();
  timer_.start();
}

void GuiStallProbe::stop() {
  if (!running_) return;
  timer_.stop();
  seconds_ = since_start_.nsecsElapsed() / 1e9;
  running_ = false;
}

void GuiStallProbe::Tick() {
  const double gap_ms = clock_.nsecsElapsed() / 1e6;
  clock_.restart();
  stalls_ms_.push_back(std::max(0.0, gap_ms - period_ms_));
}

void GuiStallProbe::mark(const QString& name) {
  if (running_) phases_.push_back({name, stalls_ms_.size(), since_start_.nsecsElapsed() / 1e9});
}

std::vector<std::pair<QString, StallReport>> GuiStallProbe::phases() const {
  std::vector<std::pair<QString, StallReport>> out;
  const double end_s = running_ ? since_start_.nsecsElapsed() / 1e9 : seconds_;
  for (std::size_t i = 0; i < phases_.size(); ++i) {
    const std::size_t last = i + 1 < phases_.size() ? phases_[i + 1].first_tick : stalls_ms_.size();
    const double until = i + 1 < phases_.size() ? phases_[i + 1].start_s : end_s;
    std::vector<double> part(stalls_ms_.begin() + std::ptrdiff_t(phases_[i].first_tick),
                             stalls_ms_.begin() + std::ptrdiff_t(last));
    out.emplace_back(phases_[i].name, SummariseStalls(std::move(part), until - phases_[i].start_s));
  }
  return out;
}

StallReport GuiStallProbe::report() const {
  return SummariseStalls(stalls_ms_, running_ ? since_start_.nsecsElapsed() / 1e9 : seconds_);
}

}  // namespace drillcal::ui
