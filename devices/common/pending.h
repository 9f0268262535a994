#pragma once
// Asynchronous results of device calls: a Promise (resolved once by the device) and a Pending
// (held by the caller). Continuations always run queued, in the thread of their context object,
// never inside the call that resolved them, so a GUI thread, a worker thread and a headless
// QEventLoop (Wait) all see the same behaviour. Every device adapter resolves its promises within
// the call's timeout, and a promise dropped unresolved resolves itself with an error, so Wait()
// cannot hang on a lost request.

#include "core/common/result.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QMetaObject>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

namespace drillcal::devices {

template <typename T>
class Pending;
template <typename T>
class Promise;

namespace internal {

template <typename T>
struct PendingState {
  std::mutex mutex;
  std::optional<Result<T>> result;
  std::vector<std::pair<QPointer<QObject>, std::function<void(const Result<T>&)>>> continuations;
};

// Posts `fn(result)` to the event loop of `context`'s thread (dropped if context dies first).
template <typename T>
void Deliver(const std::shared_ptr<PendingState<T>>& state, QObject* context,
             std::function<void(const Result<T>&)> fn) {
  if (context == nullptr) return;
  QMetaObject::invokeMethod(
      context, [state, fn = std::move(fn)]() { fn(*state->result); }, Qt::QueuedConnection);
}

template <typename T>
bool Resolve(const std::shared_ptr<PendingState<T>>& state, Result<T> result) {
  std::vector<std::pair<QPointer<QObject>, std::function<void(const Result<T>&)>>> todo;
  {
    std::lock_guard<std::mutex> lock(state->mutex);
    if (state->result.has_value()) return false;
    state->result.emplace(std::move(result));
    todo.swap(state->continuations);
  }
  for (auto& [context, fn] : todo) Deliver<T>(state, context.data(), std::move(fn));
  return true;
}

template <typename T>
struct IsPending : std::false_type {};
template <typename T>
struct IsPending<Pending<T>> : std::true_type {
  using Value = T;
};
template <typename T>
struct IsResult : std::false_type {};
template <typename T>
struct IsResult<Result<T>> : std::true_type {
  using Value = T;
};

}  // namespace internal

// The caller's side of an asynchronous device call; cheap to copy, all copies share one result.
template <typename T>
class Pending {
 public:
  // An already resolved Pending (continuations still run queued).
  static Pending Ready(Result<T> result) {
    Pending p;
    internal::Resolve<T>(p.state_, std::move(result));
    return p;
  }

  // True once the device has resolved the call (value or error).
  bool done() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->result.has_value();
  }

  // The result; only valid when done().
  const Result<T>& result() const {
    DRILLCAL_CHECK(done());
    return *state_->result;
  }

  // Runs fn(result) once, queued in the thread of `context`; never runs if context is destroyed
  // first.
  void Then(QObject* context, std::function<void(const Result<T>&)> fn) const {
    DRILLCAL_CHECK(context != nullptr);
    {
      std::lock_guard<std::mutex> lock(state_->mutex);
      if (!state_->result.has_value()) {
        state_->continuations.emplace_back(QPointer<QObject>(context), std::move(fn));
        return;
      }
    }
    internal::Deliver<T>(state_, context, std::move(fn));
  }

  // Chains a synchronous step: fn(const T&) -> Result<U>; errors pass through unchanged.
  template <typename F, typename R = std::invoke_result_t<F, const T&>,
            typename U = typename internal::IsResult<R>::Value>
  Pending<U> Map(QObject* context, F fn) const {
    Promise<U> next;
    Then(context, [next, fn = std::move(fn)](const Result<T>& r) {
      if (!r.ok()) {
        next.Resolve(r.error());
      } else {
        next.Resolve(fn(r.value()));
      }
    });
    return next.pending();
  }

  // Chains an asynchronous step: fn(const T&) -> Pending<U>; errors pass through unchanged.
  template <typename F, typename R = std::invoke_result_t<F, const T&>,
            typename U = typename internal::IsPending<R>::Value>
  Pending<U> AndThen(QObject* context, F fn) const {
    Promise<U> next;
    QPointer<QObject> guard(context);
    Then(context, [next, guard, fn = std::move(fn)](const Result<T>& r) {
      if (!r.ok()) {
        next.Resolve(r.error());
        return;
      }
      fn(r.value()).Then(guard.data(), [next](const Result<U>& u) { next.Resolve(u); });
    });
    return next.pending();
  }

  // Runs a local QEventLoop until the call is resolved (for the CLI and tests; do not call it from
  // a continuation on a GUI thread). `safety_ms` > 0 bounds the wait even if an adapter misbehaved.
  Result<T> Wait(int safety_ms = -1) const {
    DRILLCAL_CHECK(QCoreApplication::instance() != nullptr);
    if (!done()) {
      QEventLoop loop;
      Then(&loop, [&loop](const Result<T>&) { loop.quit(); });
      if (safety_ms > 0) QTimer::singleShot(safety_ms, &loop, &QEventLoop::quit);
      loop.exec();
      if (!done()) {
        return MakeError(ErrorCode::kInternal,
                         "internal: a device call was not resolved within its safety bound of " +
                             std::to_string(safety_ms) + " ms; please report this as a bug");
      }
    }
    return *state_->result;
  }

 private:
  friend class Promise<T>;
  Pending() : state_(std::make_shared<internal::PendingState<T>>()) {}
  explicit Pending(std::shared_ptr<internal::PendingState<T>> s) : state_(std::move(s)) {}
  std::shared_ptr<internal::PendingState<T>> state_;
};

// The device's side of an asynchronous call. Resolve() is thread-safe and takes effect once; when
// the last copy of an unresolved Promise is destroyed the call resolves with an "abandoned" error.
template <typename T>
class Promise {
 public:
  Promise()
      : state_(std::make_shared<internal::PendingState<T>>()),
        guard_(std::make_shared<Guard>(state_)) {}

  // The Pending handed to the caller.
  Pending<T> pending() const { return Pending<T>(state_); }

  // Resolves the call; returns false (and does nothing) if it was already resolved.
  bool Resolve(Result<T> result) const { return internal::Resolve<T>(state_, std::move(result)); }

  // True once resolved.
  bool resolved() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->result.has_value();
  }

 private:
  struct Guard {
    explicit Guard(std::shared_ptr<internal::PendingState<T>> s) : state(std::move(s)) {}
    ~Guard() {
      internal::Resolve<T>(state, MakeError(ErrorCode::kInternal,
                                            "the device call was abandoned before it completed "
                                            "(the device connection was closed); retry the step"));
    }
    std::shared_ptr<internal::PendingState<T>> state;
  };
  std::shared_ptr<internal::PendingState<T>> state_;
  std::shared_ptr<Guard> guard_;
};

}  // namespace drillcal::devices
