#pragma once
// Cognex In-Sight Native Mode simulator (telnet-style, default port 23): optional welcome line,
// "User: " and "Password: " prompts without line ends (split across TCP segments or joined with
// other text, as chosen), login check, SO/GO online state, SE8/SW8 trigger (calls the image
// provider), RB/RI image as BMP hex with CRC-16 and a size line in bytes or hex characters,
// anything else status 0 (unrecognised). Each firmware variant and each bad input is an option.

#include "devices/sim/fault_injector.h"

#include <opencv2/core.hpp>

#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <string>

namespace drillcal::devices::sim {

// Loopback In-Sight Native Mode server.
class InSightServer : public SimulatorServer {
  Q_OBJECT

 public:
  // The image acquired at a trigger (CV_8UC1); an empty Mat makes the trigger fail (status -2).
  using ImageProvider = std::function<cv::Mat()>;

  // How the login text reaches the client.
  enum class Segments {
    kSplit,   // every piece of login text in 3-byte TCP writes ("Use", "r: "), 1 ms apart
    kJoined,  // one write per step, joined with the neighbouring text: welcome + "User: ",
              // the echoed user name + "Password: ", the echoed line end + "User Logged In"
  };
  // The number on the RB/RI size line.
  enum class SizeLine {
    kBytes,       // BMP bytes
    kHexChars,    // hex characters (twice the bytes)
    kNeither,     // bytes + 7: fits neither interpretation (fault)
    kNotANumber,  // "12AB?" (fault)
  };
  // Bad login input (faults; the transport faults of faults() never touch the login).
  enum class LoginFault {
    kNone,
    kGarbageUserPrompt,      // binary garbage instead of the welcome line and "User: "
    kGarbagePasswordPrompt,  // binary garbage instead of "Password: "
    kRefuse,                 // "Invalid Password" + "User: " even for the right password
    kRefuseByPrompt,         // a bare new "User: " prompt, no message, even for the right one
  };

  struct Options {
    std::string model = "5403";
    std::string user = "admin";
    std::string password;   // empty, as delivered
    int error_status = -4;  // status sent for FaultKind::kErrorReply
    bool banner = true;     // "Welcome to In-Sight(tm) ..." before the first prompt
    Segments segments = Segments::kSplit;
    SizeLine size_line = SizeLine::kBytes;
    LoginFault login_fault = LoginFault::kNone;
    size_t truncate_image_bytes = 0;  // > 0: RB/RI send only this many BMP bytes (the size line
                                      // and header unchanged), then the CRC of what was sent
  };

  explicit InSightServer(Options options, QObject* parent = nullptr);
  explicit InSightServer(QObject* parent = nullptr) : InSightServer(Options{}, parent) {}

  // Replaces the image provider (default: a 640 x 480 test pattern that changes per trigger).
  void SetImageProvider(ImageProvider provider) { provider_ = std::move(provider); }
  // Triggers served so far.
  int triggers() const { return triggers_; }
  // Images sent so far.
  int images_sent() const { return images_sent_; }
  // Options as given; tests change variants between sessions (a new session uses them at once).
  Options& options() { return options_; }

 protected:
  std::optional<Reply> TakeRequest(Session& s) override;
  void OnSessionStarted(Session& s) override;

 private:
  bool Acquire();
  // Sends login text as the segment option says (outside the request/reply flow).
  void SendLogin(Session& s, const std::string& bytes);
  void SendNextPiece(const QTcpSocket* key);
  std::string ImageReply(const std::string& bmp) const;

  struct Outbox {
    QPointer<QTcpSocket> socket;
    std::deque<std::string> pieces;
  };
  std::map<const QTcpSocket*, Outbox> outbox_;  // split login text still to send, per session

  Options options_;
  ImageProvider provider_;
  cv::Mat current_;
  bool online_ = true;
  int triggers_ = 0;
  int images_sent_ = 0;
  int session_counter_ = 0;
};

// The default test pattern: pixel (x, y) = (x + 2 y + 16 frame) mod 256, 640 x 480.
cv::Mat InSightTestPattern(int frame, int width = 640, int height = 480);

}  // namespace drillcal::devices::sim
