#pragma once
// Cognex In-Sight Native Mode (telnet, port 23) (pure, no Qt).
// On connect: optionally "Welcome to In-Sight(tm) <model> Session N\r\n" (some firmware sends only
// the prompt), then the prompts "User: " and "Password: " WITHOUT line ends, each possibly split
// across TCP segments or joined with other text; success "User Logged In\r\n". Commands: two
// letters + parameters + CR LF; replies start with a status line (1 OK, 0 unrecognised, < 0
// failed). RB/RI: status, size line, hex text in lines (80 characters), then a 4-hex-digit CRC-16
// (polynomial 0x1021, initial 0) over the ASCII hex characters; decoded it is a BMP whose own
// header gives its size. The size line is the byte count on some sources and the hex character
// count (twice the bytes) on others: both are accepted, any other value is an error.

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
// no line end and may arrive in pieces, after a welcome line or an echo); consumes everything up
// to and including the prompt and one following space. Binary bytes, too many lines or too much
// text without the prompt fail (kParse). While waiting for "Password:", a new "User:" prompt
// means the camera refused the user name (kDevice).
Decoded<Ok> DecodeInSightPrompt(std::string_view bytes, std::string_view prompt);

// Decodes the answer to the password: "User Logged In" is success; any other line, or a new
// "User:" prompt without a message, a refused login (kDevice); binary bytes a parse error.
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
  uint64_t size_line_ = 0;     // the number on the size line
  size_t line_chars_ = 0;      // hex characters on the current data line
  size_t line_width_ = 0;      // hex characters on the first data line, 0 until it ended
  int pending_nibble_ = -1;
};

// How an RB/RI size line counts the image: BMP bytes, or hex characters (twice the bytes).
enum class InSightSizeUnit { kBytes, kHexChars };

// The size line's number for a BMP of `bmp_bytes` bytes ("30774" or "61548").
std::string InSightSizeLine(size_t bmp_bytes, InSightSizeUnit unit);

// Encodes an RB/RI reply carrying `bmp`: "1", the size line, uppercase hex in 80-character
// lines, the CRC line; every line ends CR LF (used by the simulator).
std::string EncodeInSightImageReply(std::string_view bmp,
                                    InSightSizeUnit unit = InSightSizeUnit::kBytes);
// The same with `size_line` sent verbatim (simulator faults: a wrong or non-numeric size line).
std::string EncodeInSightImageReply(std::string_view bmp, std::string_view size_line);

}  // namespace drillcal::devices
