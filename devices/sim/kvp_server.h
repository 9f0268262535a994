#pragma once
// KUKAVARPROXY simulator: the real framing on loopback, a KRL variable store, hooks called when
// a variable is read or written (the virtual cell computes $POS_ACT and runs the motion
// handshake through them), and the proxy's quirks: unknown variables read as an empty value with
// status 1, PING answers PONG, written REALs are stored in single precision and printed as the
// controller does, partial aggregates update only the components written, read-only variables
// ($POS_ACT, $AXIS_ACT) refuse writes with status 0.

#include "devices/sim/fault_injector.h"

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace drillcal::devices::sim {

// Loopback KUKAVARPROXY server with a KRL variable store and hooks.
class KukaVarProxyServer : public SimulatorServer {
  Q_OBJECT

 public:
  // Supplies the value of a variable being read (full name as requested, upper case, e.g.
  // "$POS_ACT"); nullopt lets the store answer. Called before every store lookup.
  using ReadHook = std::function<std::optional<std::string>(const std::string& name)>;
  // Called after a write was stored, with the upper-case name and the value now stored.
  using WriteHook = std::function<void(const std::string& name, const std::string& stored)>;

  explicit KukaVarProxyServer(QObject* parent = nullptr);

  // Declares or overwrites a variable (name case-insensitive), value as the controller prints it.
  void SetVariable(const std::string& name, const std::string& value);
  // The stored value, or nullopt if undeclared (hooks are not consulted).
  std::optional<std::string> Variable(const std::string& name) const;
  // Writes through KUKAVARPROXY to this variable fail (status 0), as for $POS_ACT.
  void SetReadOnly(const std::string& name, bool read_only = true);
  // Adds a read hook (hooks are asked in the order added; the first value wins).
  void AddReadHook(ReadHook hook) { read_hooks_.push_back(std::move(hook)); }
  // Adds a write hook (all are called, in the order added).
  void AddWriteHook(WriteHook hook) { write_hooks_.push_back(std::move(hook)); }
  // Number of reads / writes served so far.
  int reads() const { return reads_; }
  int writes() const { return writes_; }
  // Times a request had arrived only in part when the server looked at it. The real proxy does not
  // reassemble split requests, so a client must send each request in one write: this stays 0.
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

  std::map<std::string, std::string> store_;
  std::set<std::string> read_only_;
  std::vector<ReadHook> read_hooks_;
  std::vector<WriteHook> write_hooks_;
  int reads_ = 0;
  int split_requests_ = 0;
  int writes_ = 0;
};

}  // namespace drillcal::devices::sim
