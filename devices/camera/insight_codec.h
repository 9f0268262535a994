#pragma once
// Cognex In-Sight Native Mode (telnet, port 23) (pure, no Qt).
// On connect: "Welcome to In-Sight(TM) <model> Session N\r\n", then the prompts "User: " and
// "Password: " WITHOUT line ends; success "User Logged In\r\n". Commands: two letters +
// parameters + CR LF; replies start with a status line (1 OK, 0 unrecognised, < 0 failed).
// RB/RI: status, size line, hex text in 80-character lines, then a 4-hex-digit CRC-16
// (polynomial 0x1021, initial 0) over the ASCII hex characters; decoded it is a BMP whose own
// header gives its size (the size line is ambiguous across sources and is not trusted).

#include "core/common/result.h"
#include "devices/common/decoded.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace drillcal::devices {

// CRC-16 with polynomial 0x1021, initial value 0, no reflection (CRC-16/XMODEM).
uint16_t InSightCrc16(std::string_view data, uint16_t crc = 0);

// Builds a command line: "SW8" -> "SW8\r\n".
std::string EncodeInSightCommand(std::string_view command);

// Waits for a login prompt ("User:" or "Password:") anywhere in the received bytes (prompts have
// no line end and may arrive in pieces); consumes everything up to and including the prompt and
// one following space.
Decoded<Ok> DecodeInSightPrompt(std::string_view bytes, std::string_view prompt);

// Decodes the answer to the password: "User Logged In" is success, anything else a refused login.
Decoded<Ok> DecodeInSightLoginResult(std::string_view bytes);

// Decodes a one-line status reply to `command`; status 1 is success, others an error naming it.
Decoded<int> DecodeInSightStatus(std::string_view bytes, std::string_view command);

// Sentence for a Native Mode status code of `command`.
std::string InSightStatusMeaning(int status, std::string_view command);

// Incremental decoder of an RB/RI reply; Feed() is called with all bytes received so far (the
// buffer only grows) and resumes where it stopped, so large images decode in linear time.
class InSightImageDecoder {
 public:
  // Returns the BMP file bytes once the checksum line has arrived and matched.
  Decoded<std::string> Feed(std::string_view bytes);

 private:
  enum class Stage { kStatus, kSize, kHex, kChecksum };
  Stage stage_ = Stage::kStatus;
  size_t pos_ = 0;             // next byte to look at
  std::string bmp_;            // decoded bytes so far
  uint16_t crc_ = 0;           // CRC over the hex characters so far
  size_t hex_chars_ = 0;       // hex characters consumed
  size_t expected_bytes_ = 0;  // from the BMP header, 0 until known
  int pending_nibble_ = -1;
};

// Encodes an RB/RI reply carrying `bmp`: "1", the size line (BMP bytes), uppercase hex in
// 80-character lines, the CRC line; every line ends CR LF (used by the simulator).
std::string EncodeInSightImageReply(std::string_view bmp);

}  // namespace drillcal::devices
