#pragma once

// How long the GUI thread fails to process its events: a precise timer fires every `period_ms` in
// the GUI thread, and each tick that comes later than its period records the difference as a
// stall (0 when on time). Anything that blocks the GUI thread - a slow paint, a 3D render, a
// synchronous file or device call - shows up as a stall as long as the block. Used by
// `drillcal --stall-report` over a whole virtual-cell session (docs/GUI.md, "Responsiveness").
#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <utility>
#include <vector>

namespace drillcal::ui {

struct StallReport {
  int ticks = 0;       // timer ticks seen
  double seconds = 0;  // time measured
  double p50_ms = 0;   // stall per tick: median, 99th percentile, largest
  double p99_ms = 0;
  double max_ms = 0;
  int over_16ms = 0;           // stalls longer than one 60 Hz frame
  double share_over_16ms = 0;  // share of the measured time spent in such stalls
  // "p50 0.1 ms, p99 4.2 ms, max 31.0 ms; 3 stalls over 16 ms (0.4 % of 62.0 s, 29871 ticks)".
  QString Text() const;
};

// The percentiles of `stalls_ms` measured over `seconds`.
StallReport SummariseStalls(std::vector<double> stalls_ms, double seconds);

// The signal a queued call from the workflow worker emits in the GUI thread now ("baseDone"), so
// the stall report can name a slow call (a MetaCall event says only whom it was for). GUI thread
// only; TakeGuiCallName clears it.
void NoteGuiCallName(const QByteArray& name);
QByteArray TakeGuiCallName();

class GuiStallProbe : public QObject {
 public:
  explicit GuiStallProbe(int period_ms = 2, QObject* parent = nullptr);
  void start();
  void stop();
  // Starts a new phase named `name` ("step 4"): report(phase) covers the ticks from here to the
  // next mark; the first phase (from start()) is named "step 1".
  void mark(const QString& name);
  // Over the whole measurement.
  StallReport report() const;
  // Over each phase, in order: name and report.
  std::vector<std::pair<QString, StallReport>> phases() const;

 private:
  void Tick();
  int period_ms_;
  QTimer timer_;
  QElapsedTimer clock_;
  QElapsedTimer since_start_;
  std::vector<double> stalls_ms_;
  struct Phase {
    QString name;
    std::size_t first_tick = 0;
    double start_s = 0;
  };
  std::vector<Phase> phases_;
  bool running_ = false;
  double seconds_ = 0;
};

}  // namespace drillcal::ui
