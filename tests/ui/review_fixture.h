#pragma once

#include <QString>
#include <QStringList>

namespace drillcal::ui::test {

// Session files for the review tests, made by the whole procedure on the in-process virtual cell
// (each with its own installation error and noise seed) plus two damaged files. Built once per
// test executable build (in build-dir/review_test_data) and shared by its test processes (a lock
// serialises the first build).
struct ReviewFixture {
  QString dir;                 // the library folder (sessions and damaged files)
  QStringList trend_sessions;  // Cell 3 / KR500, WING-L-0042, complete, in date order
  QString other_session;       // Cell 5 / KR360, FLAP-R-0007, interrupted after step 2
  QString garbage_file;        // not a session at all
  QString truncated_file;      // the first session cut short
  QStringList created_utc;     // creation times of trend_sessions
};

// The shared fixture (built on first use; a failure ends the test with its reason).
const ReviewFixture& Fixture();

// A private copy of `path` in a fresh temporary folder (for tests that write to a session).
QString CopyToTemp(const QString& path);

}  // namespace drillcal::ui::test
