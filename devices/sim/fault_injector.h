#pragma once
// Fault injection shared by the loopback simulators: which replies to spoil and how, plus a small
// TCP server base that accepts sessions and sends replies through the injector.

#include "core/common/result.h"

#include <QObject>
#include <QPointer>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace drillcal::devices::sim {

// What happens to a reply.
enum class FaultKind {
  kNone,          // sent as is
  kDelay,         // sent after delay_ms
  kDropMidReply,  // the first half is sent, then the connection is closed
  kGarbage,       // bytes that are no valid reply are sent instead
  kErrorReply,    // the protocol's error reply is sent (KVP status 0, Keyence ER, In-Sight < 0)
  kSlowPartial,   // sent in chunk_bytes pieces, one every chunk_interval_ms
  kSilence,       // nothing is sent; the connection stays open
};

// Name of a fault kind ("drop mid-reply"), for test output.
const char* FaultKindName(FaultKind kind);

// Which replies a fault affects and its parameters.
struct FaultPlan {
  FaultKind kind = FaultKind::kNone;
  int skip = 0;               // replies sent normally before the fault starts
  int count = -1;             // replies affected after that (-1: all)
  int delay_ms = 0;           // kDelay
  size_t chunk_bytes = 1;     // kSlowPartial
  int chunk_interval_ms = 1;  // kSlowPartial
};

// The bytes sent for kGarbage: no protocol accepts them as a reply (they start with 0xFF 0xFE).
extern const char kGarbageReply[];

// Decides, reply by reply, which fault applies.
class FaultInjector {
 public:
  // Replaces the plan and restarts its counters.
  void Set(const FaultPlan& plan);
  // Back to fault-free replies.
  void Clear() { Set(FaultPlan{}); }
  // The fault for the next reply (advances the counters).
  FaultKind Next();
  const FaultPlan& plan() const { return plan_; }
  // Number of replies spoilt so far under the current plan.
  int injected() const { return injected_; }

 private:
  FaultPlan plan_;
  int seen_ = 0;
  int injected_ = 0;
};

// A loopback TCP server speaking one protocol. Subclasses turn received bytes into replies;
// the base handles sessions, one reply at a time per session, faults, client limit and idle drop.
class SimulatorServer : public QObject {
  Q_OBJECT

 public:
  explicit SimulatorServer(QObject* parent = nullptr);
  ~SimulatorServer() override;

  // Starts listening; port 0 picks a free port. Returns the bound port.
  Result<uint16_t> Listen(const std::string& host = "127.0.0.1", uint16_t port = 0);
  // Stops listening and closes every session.
  void Close();
  // Closes every session but keeps listening (a controller dropping its clients).
  void DropSessions();
  // The bound port (0 when not listening).
  uint16_t port() const;
  // Fault plan applied to the replies of every session.
  FaultInjector& faults() { return faults_; }
  // At most this many simultaneous clients (KVP: 10). Further connections are closed at once, or,
  // with `newest_wins`, the oldest session is closed to make room (a client that reconnects after
  // dropping its socket is not locked out by the server noticing the drop late).
  void SetMaxClients(int n, bool newest_wins = false) {
    max_clients_ = n;
    newest_wins_ = newest_wins;
  }
  // Sessions without a request for this long are closed (KVP drops idle clients after ~30 s).
  void SetIdleTimeoutMs(int ms) { idle_timeout_ms_ = ms; }
  // Connections accepted so far.
  int accepted_connections() const { return accepted_; }
  // Sessions open now.
  int open_sessions() const { return static_cast<int>(sessions_.size()); }
  // Replies sent (or spoilt) so far.
  int replies() const { return replies_; }

 signals:
  // A request was handled (after its reply was queued); for tests and logs.
  void requestHandled(const QString& summary);

 protected:
  // One reply and its protocol-specific error variant (for kErrorReply).
  struct Reply {
    std::string bytes;
    std::string error_bytes;
    bool faultable = true;     // false for login prompts
    bool close_after = false;  // close the session after sending
  };
  struct Session {
    int id = 0;
    QPointer<QTcpSocket> socket;
    std::string buffer;
    bool busy = false;
    QTimer idle;
    int stage = 0;  // protocol state (login stage for In-Sight)
    std::string user;
  };

  // Takes one complete request from `s.buffer` and returns its reply; nullopt if incomplete.
  virtual std::optional<Reply> TakeRequest(Session& s) = 0;
  // Called when a session starts (In-Sight greets the client).
  virtual void OnSessionStarted(Session& s) { (void)s; }
  // Sends bytes outside the request/reply flow (no faults), optionally in two pieces.
  void SendUnsolicited(Session& s, const std::string& bytes, bool split);

 private:
  void OnNewConnection();
  void Process(int session_id);
  void Send(int session_id, std::string bytes, FaultKind kind, bool close_after);
  void SendChunks(int session_id, std::shared_ptr<std::string> bytes, size_t offset,
                  bool close_after);
  void Finish(int session_id, bool close_after);
  Session* Find(int session_id);
  void CloseSession(int session_id);

  QTcpServer server_;
  std::map<int, std::unique_ptr<Session>> sessions_;
  FaultInjector faults_;
  int next_id_ = 1;
  int max_clients_ = 10;
  bool newest_wins_ = false;
  int idle_timeout_ms_ = 0;
  int accepted_ = 0;
  int replies_ = 0;
};

}  // namespace drillcal::devices::sim
