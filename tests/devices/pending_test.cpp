#include "devices/common/pending.h"

#include "tests/devices/test_util.h"

#include <QThread>
#include <catch2/catch.hpp>

#include <thread>

using namespace drillcal;
using namespace drillcal::devices;
using namespace drillcal::devices::test;

TEST_CASE(
    "Pending delivers once, queued, in the context's thread even when resolved from another "
    "thread") {
  App();
  Promise<int> p;
  QObject context;
  int calls = 0;
  QThread* seen = nullptr;
  p.pending().Then(&context, [&](const Result<int>& r) {
    ++calls;
    seen = QThread::currentThread();
    CHECK(*r == 42);
  });
  std::thread worker([p] {
    p.Resolve(42);
    p.Resolve(7);  // ignored
  });
  worker.join();
  CHECK(calls == 0);  // never synchronous
  REQUIRE(WaitUntil([&] { return calls == 1; }));
  CHECK(seen == QThread::currentThread());
  CHECK(*p.pending().result() == 42);
  // Then() after resolution still runs queued.
  int late = 0;
  p.pending().Then(&context, [&](const Result<int>&) { ++late; });
  CHECK(late == 0);
  REQUIRE(WaitUntil([&] { return late == 1; }));
}

TEST_CASE(
    "Pending skips continuations whose context died, and a dropped promise resolves as abandoned") {
  App();
  Promise<int> p;
  int calls = 0;
  {
    QObject context;
    p.pending().Then(&context, [&](const Result<int>&) { ++calls; });
  }
  p.Resolve(1);
  WaitUntil([] { return false; }, 50);
  CHECK(calls == 0);
  Pending<std::string> orphan = [] {
    Promise<std::string> lost;
    return lost.pending();
  }();
  auto r = Await(orphan);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("abandoned") != std::string::npos);
}

TEST_CASE("Pending Map and AndThen chain values and pass errors through") {
  App();
  QObject ctx;
  Promise<int> p;
  auto chained = p.pending()
                     .Map(&ctx, [](const int& v) -> Result<int> { return v * 2; })
                     .AndThen(&ctx, [](const int& v) {
                       return Pending<std::string>::Ready(std::to_string(v));
                     });
  p.Resolve(21);
  auto r = Await(chained);
  REQUIRE(r.ok());
  CHECK(*r == "42");
  bool called = false;
  auto failed = Pending<int>::Ready(MakeError(ErrorCode::kTimeout, "slow"))
                    .Map(&ctx, [&](const int&) -> Result<int> {
                      called = true;
                      return 1;
                    });
  auto f = Await(failed);
  REQUIRE_FALSE(f.ok());
  CHECK(f.error().code == ErrorCode::kTimeout);
  CHECK_FALSE(called);
}

TEST_CASE("Pending Wait is bounded by its safety limit") {
  App();
  Promise<int> never;
  QElapsedTimer t;
  t.start();
  auto r = never.pending().Wait(100);
  CHECK(t.elapsed() < 2000);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kInternal);
}
