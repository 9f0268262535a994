#pragma once
// KUKAVARPROXY simulator: the real framing on loopback, a KRL variable store, hooks called when
// a variable is read or written (the virtual cell computes $POS_ACT and runs the motion
// handshake through them), and the proxy's quirks: unknown variables read as an empty value with
// status 1, PING answers PONG, written REALs are stored in single precision and printed as the
// controller does, partial aggregates update only the components written, read-only variables
// ($POS_ACT, $AXIS_ACT) refuse writes with status 0, at most 10 clients, idle clients dropped
// after 30 s, several requests in one segment answered in order, a request split over several
// segments reassembled. The variants seen across proxies (length field with or without the tail,
// failure tail 00 01 00 or 00 00 00, no reassembly) and malformed replies can be chosen.

#include "devices/robot/kvp_codec.h"
#include "devices/sim/fault_injector.h"

#include <QDateTime>

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace drillcal::devices::sim {

// Replies spoilt in a KUKAVARPROXY-specific way (beside the transport faults of faults()).
enum class KvpReplyFault {
  kNone,
  kWrongId,    // the reply carries another message id (a late reply to an earlier request)
  kBadLength,  // the length field fits neither convention
  kBadTail,    // the 3 tail bytes are no status (00 07 05)
  kTruncated,  // the tail is never sent; the connection stays open
};

// Loopback KUKAVARPROXY server with a KRL variable store and hooks.
class KukaVarProxyServer : public SimulatorServer {
  Q_OBJECT

 public:
  // How this proxy behaves where implementations differ, and its limits.
  struct Options {
    int max_clients = 10;         // the 11th connection is closed at once
    int idle_timeout_ms = 30000;  // a client without a request for this long is dropped (0: never)
    KvpReplyLength reply_length = KvpReplyLength::kCountsTail;  // the capture's convention
    bool zero_failure_tail = false;  // failure tail 00 00 00 instead of 00 01 00
    // false: like the original proxy, a request that has arrived only in part when the server
    // reads it is not reassembled: the client is dropped (split_requests() counts it).
    bool reassemble_split_requests = true;
  };

  // Supplies the value of a variable being read (full name as requested, upper case, e.g.
  // "$POS_ACT"); nullopt lets the store answer. Called before every store lookup.
  using ReadHook = std::function<std::optional<std::string>(const std::string& name)>;
  // Called after a write was stored, with the upper-case name and the value now stored.
  using WriteHook = std::function<void(const std::string& name, const std::string& stored)>;

  explicit KukaVarProxyServer(QObject* parent = nullptr);
  explicit KukaVarProxyServer(Options options, QObject* parent = nullptr);

  // Replaces the options (sessions already open keep their idle timer until their next request).
  void SetOptions(const Options& options);
  const Options& options() const { return options_; }

  // Declares what a KRC has and KVP tools read, where not declared yet, formatted as a KRC prints
  // it: $MODE_OP #T1, $OV_PRO 100 (writable, INT 0..100), $PRO_STATE1 #P_FREE, $PERI_RDY TRUE,
  // $ROBNAME[] "KR500R2830 MT", $TOOL/$BASE {FRAME: ...}, $AXIS_ACT {E6AXIS: ...},
  // $POS_ACT {E6POS: ...}, $DATE (the PC's clock, see FormatKrlDate), TOOL_DATA[1..16],
  // BASE_DATA[1..32], TOOL_NAME[n,], BASE_NAME[n,]. Read-only as through KVP on a KRC: $POS_ACT,
  // $AXIS_ACT, $MODE_OP, $PRO_STATE1, $PERI_RDY, $ROBNAME[], $DATE, $BASE, $TOOL.
  void DeclareKrcSystemVariables(const std::string& robot_name = "KR500R2830 MT");
  // $DATE as a KRC prints it: "{DATE: CSEC 0, SEC 12, MIN 5, HOUR 13, DAY 22, MONTH 12, YEAR
  // 2026}".
  static std::string FormatKrlDate(const QDateTime& time);

  // Declares or overwrites a variable (name case-insensitive), value as the controller prints it.
  void SetVariable(const std::string& name, const std::string& value);
  // The stored value, or nullopt if undeclared (hooks are not consulted).
  std::optional<std::string> Variable(const std::string& name) const;
  // Writes through KUKAVARPROXY to this variable fail (status 0), as for $POS_ACT.
  void SetReadOnly(const std::string& name, bool read_only = true);
  // Checks a write to the whole variable: returns the value to store, or nullopt to refuse the
  // write (status 0) as a KRC refuses a value outside the variable's type or range.
  using WriteCheck = std::function<std::optional<std::string>(const std::string& value)>;
  void SetWriteCheck(const std::string& name, WriteCheck check);
  // Spoils the next `count` replies (-1: all) in a KUKAVARPROXY-specific way.
  void InjectReplyFault(KvpReplyFault fault, int count = 1);
  // Adds a read hook (hooks are asked in the order added; the first value wins).
  void AddReadHook(ReadHook hook) { read_hooks_.push_back(std::move(hook)); }
  // Adds a write hook (all are called, in the order added).
  void AddWriteHook(WriteHook hook) { write_hooks_.push_back(std::move(hook)); }
  // Number of reads / writes served so far.
  int reads() const { return reads_; }
  int writes() const { return writes_; }
  // Times a request had arrived only in part when the server looked at it. The original proxy does
  // not reassemble split requests (see Options), so a client must send each request in one write:
  // for drillcal's client this stays 0.
  int split_requests() const { return split_requests_; }

  // The value as the controller stores and prints it: REAL components rounded to single
  // precision and printed with 9 significant digits ("284.994965", "2.22039314E-12").
  static std::string NormaliseValue(const std::string& value);

 protected:
  std::optional<Reply> TakeRequest(Session& s) override;

 private:
  std::string Read(const std::string& upper_name);
  bool Write(const std::string& upper_name, const std::string& value, std::string& stored);
  std::optional<std::string> Lookup(const std::string& upper_name);

  std::string Spoil(std::string bytes);

  Options options_;
  std::map<std::string, std::string> store_;
  std::set<std::string> read_only_;
  std::map<std::string, WriteCheck> write_checks_;
  KvpReplyFault reply_fault_ = KvpReplyFault::kNone;
  int reply_fault_count_ = 0;
  std::vector<ReadHook> read_hooks_;
  std::vector<WriteHook> write_hooks_;
  int reads_ = 0;
  int split_requests_ = 0;
  int writes_ = 0;
};

}  // namespace drillcal::devices::sim
