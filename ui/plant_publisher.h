#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <set>

namespace drillcal::ui {

// What one background publish run did (for the status line and tests).
struct PlantPublishRun {
  QString text;       // "Plant library: 1 session published, 0 queued" or why not
  bool ok = false;    // every due entry was published (nothing failed, server reached)
  int remaining = 0;  // entries still queued in the queues worked
  int published = 0;  // inserted + replaced + unchanged
  bool idle = false;  // nothing was due and nothing failed: the last attempt's line still holds
};

// Publishes closed sessions to the plant library in the background (docs/PLANT_LIBRARY.md,
// "The queue"): a closed session is added to the publish queue beside it
// (drillcal-publish-queue.sqlite) and a timer works the known queues off the GUI thread. The
// retry logic, back-off and idempotence are core/plant's PublishQueue::Drain: a tick publishes
// only the entries that are due, so a server that is down costs a few seconds of a worker thread
// per back-off step and nothing on the GUI thread. Nothing is published while no URI is set
// (sessions closed meanwhile are still queued).
class PlantPublisher : public QObject {
  Q_OBJECT
 public:
  explicit PlantPublisher(QObject* parent = nullptr);
  ~PlantPublisher() override;

  // The plant database (empty: none) and whether the images are published too. A changed setting
  // publishes at once, also the entries still in their back-off (a corrected URI is tried now).
  void setDatabase(const QString& uri, bool include_images);
  QString database() const { return uri_; }
  // Queues the session file `path` in the queue beside it and publishes at once (off the GUI
  // thread); that queue is worked on every tick from then on.
  void enqueueSession(const QString& path);
  // Queues `path` beside it without publishing (now, on this thread: a quick SQLite write), for
  // the next run or the next start; false when the queue cannot be written.
  bool queueForLater(const QString& path);
  // Works the queue file `queue_path` on every tick when it exists (a session folder's queue
  // from an earlier run); not created by watching.
  void watchQueue(const QString& queue_path);
  // Milliseconds between ticks (default 60 s; the queue's own back-off decides what is due).
  void setInterval(int ms);
  // True while a run is pending or runs.
  bool isBusy() const { return running_ || again_; }
  // The last run's line ("" before the first).
  const PlantPublishRun& lastRun() const { return last_; }

 public slots:
  // Works every known queue now (a run already going is followed by one more).
  void publishNow();

 signals:
  // A run ended; `text` is its line for the status bar.
  void stateChanged(const QString& text);

 private:
  void finished();

  QString uri_;
  bool images_ = false;
  std::set<QString> queues_;
  QStringList to_add_;  // sessions to queue with the next run
  QTimer timer_;
  QFutureWatcher<PlantPublishRun> watcher_;
  bool running_ = false, again_ = false;
  bool force_ = false;  // the next run retries every entry (the database setting changed)
  PlantPublishRun last_;
};

}  // namespace drillcal::ui
