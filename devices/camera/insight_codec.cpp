#include "devices/camera/insight_codec.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "devices/common/device_error.h"
#include "devices/common/line_reader.h"

#include <cctype>
#include <charconv>
#include <cstdio>

namespace drillcal::devices {
namespace {

constexpr size_t kMaxBmpBytes = 64u << 20;  // 64 MiB (a 5 MP mono BMP is 5 MB)
constexpr size_t kMaxPreamble = 2048;       // welcome text before a prompt / status line
constexpr size_t kMaxPreambleLines = 8;     // lines of welcome text before a prompt

// A byte no login text contains: control characters other than CR, LF, TAB and NUL, DEL, 0xFF.
bool IsBinary(char ch) {
  const auto c = static_cast<unsigned char>(ch);
  return (c < 0x20 && c != '\r' && c != '\n' && c != '\t' && c != 0) || c == 0x7F || c == 0xFF;
}

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool ParseStatus(std::string_view text, int& out) {
  text = Trimmed(text);
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && ec == std::errc() && p == text.data() + text.size();
}

Error Garbage(const std::string& what, std::string_view bytes) {
  return MakeError(ErrorCode::kParse,
                   what + " ('" + PrintableBytes(std::string(bytes.substr(0, 40))) + "')");
}

uint32_t LeU32(const std::string& b, size_t at) {
  return static_cast<uint32_t>(static_cast<uint8_t>(b[at])) |
         static_cast<uint32_t>(static_cast<uint8_t>(b[at + 1])) << 8 |
         static_cast<uint32_t>(static_cast<uint8_t>(b[at + 2])) << 16 |
         static_cast<uint32_t>(static_cast<uint8_t>(b[at + 3])) << 24;
}

}  // namespace

uint16_t InSightCrc16(std::string_view data, uint16_t crc) {
  for (unsigned char byte : data) {
    crc ^= static_cast<uint16_t>(byte) << 8;
    for (int k = 0; k < 8; ++k)
      crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<uint16_t>(crc << 1);
  }
  return crc;
}

std::string EncodeInSightCommand(std::string_view command) { return std::string(command) + "\r\n"; }

Decoded<Ok> DecodeInSightPrompt(std::string_view bytes, std::string_view prompt) {
  const std::string name(prompt);
  const bool password = StartsWithNoCase(prompt, "Password");
  size_t lines = 0;
  for (size_t i = 0; i < bytes.size(); ++i) {
    const std::string_view rest = bytes.substr(i);
    if (StartsWithNoCase(rest, prompt)) {
      size_t end = i + prompt.size();
      if (end < bytes.size() && bytes[end] == ' ') ++end;
      return Decoded<Ok>::Done(Ok{}, end);
    }
    if (password && StartsWithNoCase(rest, "User:")) {
      return Decoded<Ok>::Fail(
          MakeError(ErrorCode::kDevice,
                    DRILLCAL_TEXT("the camera refused the user name (it asked for the user name "
                                  "again instead of the password); check the user name (factory "
                                  "default: admin)")),
          bytes.size());
    }
    if (IsBinary(bytes[i])) {
      return Decoded<Ok>::Fail(
          Garbage(Format(DRILLCAL_TEXT("the camera sent binary bytes instead of the '%s' prompt"),
                         name.c_str()),
                  bytes),
          bytes.size());
    }
    if (bytes[i] == '\n' && ++lines > kMaxPreambleLines) {
      return Decoded<Ok>::Fail(
          Garbage(Format(DRILLCAL_TEXT("the camera sent %zu lines but no '%s' prompt"), lines,
                         name.c_str()),
                  bytes),
          bytes.size());
    }
  }
  if (bytes.size() > kMaxPreamble) {
    return Decoded<Ok>::Fail(
        Garbage(Format(DRILLCAL_TEXT("the camera did not send the '%s' prompt"), name.c_str()),
                bytes),
        bytes.size());
  }
  return Decoded<Ok>::More();
}

Decoded<Ok> DecodeInSightLoginResult(std::string_view bytes) {
  size_t from = 0;
  while (from < bytes.size() && (bytes[from] == ' ' || bytes[from] == '\r' || bytes[from] == '\n'))
    ++from;
  const auto line = NextLine(bytes, from);
  const std::string_view text = line ? line->text : bytes.substr(from);
  for (char c : text) {
    if (IsBinary(c))
      return Decoded<Ok>::Fail(Garbage(DRILLCAL_TEXT("the answer to the login is not text"), text),
                               bytes.size());
  }
  if (!line) {
    if (StartsWithNoCase(text, "User:")) {
      return Decoded<Ok>::Fail(
          MakeError(ErrorCode::kDevice,
                    DRILLCAL_TEXT("the camera refused the login (it asked for the user name "
                                  "again); check the user name and password (factory default: "
                                  "admin, empty password)")),
          bytes.size());
    }
    if (bytes.size() > kMaxPreamble)
      return Decoded<Ok>::Fail(Garbage(DRILLCAL_TEXT("no answer to the login"), bytes),
                               bytes.size());
    return Decoded<Ok>::More();
  }
  if (StartsWithNoCase(Trimmed(line->text), "User Logged In"))
    return Decoded<Ok>::Done(Ok{}, line->end);
  // A refused login is followed by a new "User:" prompt; swallow whatever else has arrived.
  return Decoded<Ok>::Fail(
      MakeError(ErrorCode::kDevice,
                Format(DRILLCAL_TEXT("the camera refused the login ('%s'); check the user name and "
                                     "password (factory default: admin, empty password)"),
                       PrintableBytes(std::string(Trimmed(line->text))).c_str())),
      bytes.size());
}

Decoded<int> DecodeInSightStatus(std::string_view bytes, std::string_view command) {
  const auto line = NextLine(bytes);
  if (!line) {
    for (char c : bytes) {
      if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '\r' || c == ' ')) {
        return Decoded<int>::Fail(
            Garbage(Format(DRILLCAL_TEXT("the reply to %s is not a status line"),
                           std::string(command).c_str()),
                    bytes),
            bytes.size());
      }
    }
    if (bytes.size() > 16)
      return Decoded<int>::Fail(Garbage(DRILLCAL_TEXT("the status line is too long"), bytes),
                                bytes.size());
    return Decoded<int>::More();
  }
  int status = 0;
  if (!ParseStatus(line->text, status)) {
    return Decoded<int>::Fail(Garbage(Format(DRILLCAL_TEXT("the reply to %s is not a status line"),
                                             std::string(command).c_str()),
                                      line->text),
                              line->end);
  }
  if (status != 1) {
    return Decoded<int>::Done(MakeError(ErrorCode::kDevice, InSightStatusMeaning(status, command)),
                              line->end);
  }
  return Decoded<int>::Done(status, line->end);
}

std::string InSightStatusMeaning(int status, std::string_view command) {
  const std::string cs(command);
  const char* c = cs.c_str();
  switch (status) {
    case 1:
      return Format(DRILLCAL_TEXT("%s succeeded"), c);
    case 0:
      return Format(DRILLCAL_TEXT("the camera did not recognise the command %s (status 0); check "
                                  "the camera firmware supports Native Mode %s"),
                    c, c);
    case -1:
      return Format(DRILLCAL_TEXT("the camera could not execute %s (status -1, e.g. an invalid "
                                  "spreadsheet cell or trigger setting)"),
                    c);
    case -2:
      return Format(DRILLCAL_TEXT("the camera could not execute %s (status -2); check that the job "
                                  "is loaded and the trigger is set to Manual/Network"),
                    c);
    case -4:
      return Format(DRILLCAL_TEXT("the camera is out of memory (status -4 to %s); restart the job "
                                  "or reduce the image size"),
                    c);
    case -6:
      return Format(DRILLCAL_TEXT("the user has no Full Access (status -6 to %s); log in as admin "
                                  "or grant Full Access in the camera's user list"),
                    c);
    default:
      return Format(
          DRILLCAL_TEXT("the camera answered %s with status %d (see the In-Sight manual)"), c,
          status);
  }
}

Decoded<std::string> InSightImageDecoder::Feed(std::string_view bytes) {
  using D = Decoded<std::string>;
  while (true) {
    switch (stage_) {
      case Stage::kStatus: {
        auto st = DecodeInSightStatus(bytes.substr(pos_), "RB");
        if (!st.complete()) return D::More();
        if (!st.result->ok()) return D::Done(st.result->error(), pos_ + st.consumed);
        pos_ += st.consumed;
        stage_ = Stage::kSize;
        break;
      }
      case Stage::kSize: {
        const auto line = NextLine(bytes, pos_);
        if (!line) {
          if (bytes.size() - pos_ > 24)
            return D::Fail(
                Garbage(DRILLCAL_TEXT("the image size line is missing"), bytes.substr(pos_)),
                bytes.size());
          return D::More();
        }
        const std::string_view text = Trimmed(line->text);
        const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), size_line_);
        if (text.empty() || ec != std::errc() || p != text.data() + text.size()) {
          return D::Fail(Garbage(DRILLCAL_TEXT("the image size line is not a number"), line->text),
                         bytes.size());
        }
        pos_ = line->end;
        stage_ = Stage::kHex;
        break;
      }
      case Stage::kHex: {
        while (pos_ < bytes.size() && (expected_bytes_ == 0 || bmp_.size() < expected_bytes_)) {
          const char c = bytes[pos_];
          if (c == '\r' || c == '\n') {
            ++pos_;
            if (line_chars_ == 0) continue;
            if (line_width_ == 0) {
              line_width_ = line_chars_;
            } else if (line_chars_ < line_width_) {
              // Only the last data line may be short: the data stopped early and what follows
              // (the checksum line) was read as image data.
              return D::Fail(
                  MakeError(
                      ErrorCode::kParse,
                      Format(DRILLCAL_TEXT("the image is truncated: a line of %llu hex "
                                           "characters (the first had %llu) ends the data "
                                           "after %llu of %s bytes (the BMP header's size)"),
                             static_cast<unsigned long long>(line_chars_),
                             static_cast<unsigned long long>(line_width_),
                             static_cast<unsigned long long>(bmp_.size()),
                             expected_bytes_ ? std::to_string(expected_bytes_).c_str() : "?")),
                  bytes.size());
            }
            line_chars_ = 0;
            continue;
          }
          const int v = HexValue(c);
          if (v < 0)
            return D::Fail(Garbage(DRILLCAL_TEXT("the image data contains a non-hex character"),
                                   bytes.substr(pos_)),
                           bytes.size());
          crc_ = InSightCrc16(std::string_view(&c, 1), crc_);
          ++hex_chars_;
          ++line_chars_;
          ++pos_;
          if (pending_nibble_ < 0) {
            pending_nibble_ = v;
            continue;
          }
          bmp_.push_back(static_cast<char>(pending_nibble_ << 4 | v));
          pending_nibble_ = -1;
          if (bmp_.size() == 2 && (bmp_[0] != 'B' || bmp_[1] != 'M')) {
            return D::Fail(
                MakeError(
                    ErrorCode::kParse,
                    DRILLCAL_TEXT("the image data is not a BMP (it does not start with 'BM')")),
                bytes.size());
          }
          if (bmp_.size() == 6) {
            expected_bytes_ = LeU32(bmp_, 2);
            if (expected_bytes_ < 54 || expected_bytes_ > kMaxBmpBytes) {
              return D::Fail(
                  MakeError(ErrorCode::kParse,
                            Format(DRILLCAL_TEXT("the BMP header gives an implausible size of %llu "
                                                 "bytes"),
                                   static_cast<unsigned long long>(expected_bytes_))),
                  bytes.size());
            }
            if (size_line_ != expected_bytes_ && size_line_ != 2 * uint64_t{expected_bytes_}) {
              return D::Fail(
                  MakeError(ErrorCode::kParse,
                            Format(DRILLCAL_TEXT("the image size line says %llu, which "
                                                 "is neither the BMP header's %llu "
                                                 "bytes nor its %llu hex characters "
                                                 "(truncated or corrupt image)"),
                                   static_cast<unsigned long long>(size_line_),
                                   static_cast<unsigned long long>(expected_bytes_),
                                   static_cast<unsigned long long>(2 * expected_bytes_))),
                  bytes.size());
            }
            bmp_.reserve(expected_bytes_);
          }
        }
        if (expected_bytes_ == 0 || bmp_.size() < expected_bytes_) return D::More();
        stage_ = Stage::kChecksum;
        break;
      }
      case Stage::kChecksum: {
        while (pos_ < bytes.size() && (bytes[pos_] == '\r' || bytes[pos_] == '\n')) ++pos_;
        const auto line = NextLine(bytes, pos_);
        if (!line) {
          if (bytes.size() - pos_ > 8)
            return D::Fail(
                Garbage(DRILLCAL_TEXT("the checksum line is malformed"), bytes.substr(pos_)),
                bytes.size());
          return D::More();
        }
        const std::string_view text = Trimmed(line->text);
        unsigned value = 0;
        const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), value, 16);
        if (text.size() != 4 || ec != std::errc() || p != text.data() + text.size()) {
          return D::Fail(
              Garbage(DRILLCAL_TEXT("the checksum line is not 4 hex digits"), line->text),
              line->end);
        }
        if (value != crc_) {
          return D::Fail(
              MakeError(ErrorCode::kCorrupt,
                        Format(DRILLCAL_TEXT("the image checksum does not match (camera %04X, "
                                             "computed %04X)"),
                               value, static_cast<unsigned>(crc_))),
              line->end);
        }
        return D::Done(std::move(bmp_), line->end);
      }
    }
  }
}

std::string InSightSizeLine(size_t bmp_bytes, InSightSizeUnit unit) {
  return std::to_string(unit == InSightSizeUnit::kHexChars ? 2 * bmp_bytes : bmp_bytes);
}

std::string EncodeInSightImageReply(std::string_view bmp, InSightSizeUnit unit) {
  return EncodeInSightImageReply(bmp, InSightSizeLine(bmp.size(), unit));
}

std::string EncodeInSightImageReply(std::string_view bmp, std::string_view size_line) {
  static const char* kHex = "0123456789ABCDEF";
  std::string hex;
  hex.reserve(bmp.size() * 2);
  for (unsigned char b : bmp) {
    hex.push_back(kHex[b >> 4]);
    hex.push_back(kHex[b & 15]);
  }
  std::string out = "1\r\n" + std::string(size_line) + "\r\n";
  out.reserve(out.size() + hex.size() + hex.size() / 40 + 16);
  for (size_t i = 0; i < hex.size(); i += 80) {
    out.append(hex, i, 80);
    out += "\r\n";
  }
  char crc[8];
  std::snprintf(crc, sizeof(crc), "%04X", InSightCrc16(hex));
  out += crc;
  out += "\r\n";
  return out;
}

}  // namespace drillcal::devices
