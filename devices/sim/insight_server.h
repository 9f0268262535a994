#pragma once
// Cognex In-Sight Native Mode simulator (telnet-style, default port 23): greeting, "User: " and
// "Password: " prompts without line ends (sent in two pieces to exercise fragmented reads),
// login check, SO/GO online state, SE8/SW8 trigger (calls the image provider), RB/RI image as
// BMP hex with CRC-16, anything else status 0 (unrecognised).

#include "devices/sim/fault_injector.h"

#include <opencv2/core.hpp>

#include <functional>
#include <string>

namespace drillcal::devices::sim {

// Loopback In-Sight Native Mode server.
class InSightServer : public SimulatorServer {
  Q_OBJECT

 public:
  // The image acquired at a trigger (CV_8UC1); an empty Mat makes the trigger fail (status -2).
  using ImageProvider = std::function<cv::Mat()>;

  struct Options {
    std::string model = "5403";
    std::string user = "admin";
    std::string password;       // empty, as delivered
    int error_status = -4;      // status sent for FaultKind::kErrorReply
    bool split_prompts = true;  // send each prompt in two TCP writes
  };

  explicit InSightServer(Options options, QObject* parent = nullptr);
  explicit InSightServer(QObject* parent = nullptr) : InSightServer(Options{}, parent) {}

  // Replaces the image provider (default: a 640 x 480 test pattern that changes per trigger).
  void SetImageProvider(ImageProvider provider) { provider_ = std::move(provider); }
  // Triggers served so far.
  int triggers() const { return triggers_; }
  // Images sent so far.
  int images_sent() const { return images_sent_; }

 protected:
  std::optional<Reply> TakeRequest(Session& s) override;
  void OnSessionStarted(Session& s) override;

 private:
  bool Acquire();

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
