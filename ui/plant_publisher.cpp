#include "ui/plant_publisher.h"

#include "core/plant/publish_queue.h"

#include "i18n/language.h"
#include <QDir>
#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>

#include <map>
#include <vector>

namespace drillcal::ui {
namespace {

// One run on the worker thread: adds the sessions to their queues, then drains every queue.
PlantPublishRun Work(const std::string& uri, bool images, bool force,
                     const std::vector<QString>& queues, const QStringList& add) {
  PlantPublishRun run;
  std::map<QString, std::vector<std::string>> adds;  // queue file -> sessions
  for (const QString& p : add) {
    const QFileInfo f(p);
    adds[f.absoluteDir().filePath(QString::fromLatin1(plant::kQueueFileName))].push_back(
        f.absoluteFilePath().toStdString());
  }
  QStringList lines;
  bool ok = true;
  int queued_unpublished = 0;
  for (const QString& q : queues) {
    const auto it = adds.find(q);
    if (it == adds.end() && !QFileInfo::exists(q)) continue;  // watched, never made
    auto queue = plant::PublishQueue::Open(q.toStdString());
    if (!queue) {
      lines << i18n::CoreText(queue.error().message);
      ok = false;
      continue;
    }
    if (it != adds.end()) {
      for (const std::string& s : it->second) {
        if (auto st = (*queue)->Add(s); !st) {
          lines << i18n::CoreText(st.error().message);
          ok = false;
        }
      }
    }
    if (uri.empty()) {
      auto pending = (*queue)->Pending();
      if (pending) queued_unpublished += static_cast<int>(pending->size());
      continue;
    }
    plant::DrainOptions options;
    options.publish.include_images = images;
    options.force = force;
    auto report = (*queue)->Drain(uri, options);
    if (!report) {
      lines << i18n::CoreText(report.error().message);
      ok = false;
      continue;
    }
    run.remaining += report->remaining;
    run.published += report->inserted + report->replaced + report->unchanged;
    ok = ok && report->failed == 0 && !report->server_error;
    if (report->server_error || report->failed > 0 ||
        (report->inserted + report->replaced + report->unchanged) > 0)
      lines << i18n::CoreText(report->message);
  }
  if (uri.empty()) {
    run.remaining = queued_unpublished;
    run.text = queued_unpublished > 0
                   ? QObject::tr("Plant library: no database set, %1 session(s) queued")
                         .arg(queued_unpublished)
                   : QString();
    run.ok = false;
    return run;
  }
  run.ok = ok;
  run.idle = ok && lines.isEmpty();
  if (lines.isEmpty()) lines << QObject::tr("%1 session(s) queued").arg(run.remaining);
  run.text = QObject::tr("Plant library: %1").arg(lines.join(QStringLiteral("; ")));
  return run;
}

}  // namespace

PlantPublisher::PlantPublisher(QObject* parent) : QObject(parent) {
  timer_.setInterval(60 * 1000);
  connect(&timer_, &QTimer::timeout, this, &PlantPublisher::publishNow);
  connect(&watcher_, &QFutureWatcher<PlantPublishRun>::finished, this, &PlantPublisher::finished);
  timer_.start();
}

PlantPublisher::~PlantPublisher() { watcher_.waitForFinished(); }

void PlantPublisher::setDatabase(const QString& uri, bool include_images) {
  const bool changed = uri.trimmed() != uri_ || include_images != images_;
  uri_ = uri.trimmed();
  images_ = include_images;
  if (changed && !uri_.isEmpty()) {
    force_ = true;
    publishNow();
  }
}

void PlantPublisher::enqueueSession(const QString& path) {
  if (path.isEmpty()) return;
  const QFileInfo f(path);
  queues_.insert(f.absoluteDir().filePath(QString::fromLatin1(plant::kQueueFileName)));
  to_add_ << f.absoluteFilePath();
  publishNow();
}

bool PlantPublisher::queueForLater(const QString& path) {
  const QFileInfo f(path);
  const QString q = f.absoluteDir().filePath(QString::fromLatin1(plant::kQueueFileName));
  queues_.insert(q);
  auto queue = plant::PublishQueue::Open(q.toStdString());
  return queue && (*queue)->Add(f.absoluteFilePath().toStdString()).ok();
}

void PlantPublisher::watchQueue(const QString& queue_path) {
  if (queue_path.isEmpty()) return;
  queues_.insert(QFileInfo(queue_path).absoluteFilePath());
}

void PlantPublisher::setInterval(int ms) { timer_.setInterval(ms); }

void PlantPublisher::publishNow() {
  if (running_) {
    again_ = true;
    return;
  }
  if (queues_.empty()) return;
  again_ = false;
  running_ = true;
  const std::string uri = uri_.toStdString();
  const bool images = images_, force = force_;
  force_ = false;
  const std::vector<QString> queues(queues_.begin(), queues_.end());
  const QStringList add = to_add_;
  to_add_.clear();
  watcher_.setFuture(QtConcurrent::run(
      [uri, images, force, queues, add]() { return Work(uri, images, force, queues, add); }));
}

void PlantPublisher::finished() {
  running_ = false;
  const PlantPublishRun run = watcher_.result();
  // A tick that found nothing due keeps the line of the last attempt ("server ... unreachable:
  // ..., 2 sessions queued", "1 session published ...") rather than a bare count.
  if (!(run.idle && run.remaining == last_.remaining && !last_.text.isEmpty())) {
    last_ = run;
    emit stateChanged(last_.text);
  }
  if (again_) publishNow();
}

}  // namespace drillcal::ui
