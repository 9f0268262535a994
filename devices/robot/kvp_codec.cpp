#include "devices/robot/kvp_codec.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "devices/common/device_error.h"

namespace drillcal::devices {
namespace {

void PutU16(std::string& out, size_t v) {
  out.push_back(static_cast<char>((v >> 8) & 0xff));
  out.push_back(static_cast<char>(v & 0xff));
}

uint16_t GetU16(std::string_view b, size_t at) {
  return static_cast<uint16_t>((static_cast<uint8_t>(b[at]) << 8) |
                               static_cast<uint8_t>(b[at + 1]));
}

Error Malformed(const std::string& why, std::string_view bytes) {
  return MakeError(ErrorCode::kParse,
                   Format(DRILLCAL_TEXT("malformed KUKAVARPROXY reply (%s; received '%s')"),
                          why.c_str(), PrintableBytes(std::string(bytes.substr(0, 32))).c_str()));
}

std::string HexBytes(std::string_view b) {
  static const char kDigits[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : b) {
    if (!out.empty()) out += ' ';
    out += kDigits[c >> 4];
    out += kDigits[c & 15];
  }
  return out;
}

}  // namespace

Result<std::string> EncodeKvpRequest(const KvpRequest& r) {
  if (r.name.empty())
    return MakeError(ErrorCode::kInvalidArgument, DRILLCAL_TEXT("a KRL variable name is required"));
  const size_t value_part = r.function == KvpFunction::kWrite ? 2 + r.value.size() : 0;
  const size_t length = 1 + 2 + r.name.size() + value_part;
  if (length > 65535) {
    return MakeError(ErrorCode::kInvalidArgument,
                     DRILLCAL_TEXT("the variable name and value are too long for one KUKAVARPROXY "
                                   "message (at most 65535 bytes)"));
  }
  std::string out;
  out.reserve(4 + length);
  PutU16(out, r.id);
  PutU16(out, length);
  out.push_back(static_cast<char>(r.function));
  PutU16(out, r.name.size());
  out += r.name;
  if (r.function == KvpFunction::kWrite) {
    PutU16(out, r.value.size());
    out += r.value;
  }
  return out;
}

std::string EncodeKvpReply(const KvpReply& r) {
  std::string out;
  const size_t tail = r.length == KvpReplyLength::kCountsTail ? 3 : 0;
  const size_t length = 1 + 2 + r.value.size() + tail;
  DRILLCAL_CHECK(1 + 2 + r.value.size() + 3 <= 65535);
  PutU16(out, r.id);
  PutU16(out, length);
  out.push_back(static_cast<char>(r.function));
  PutU16(out, r.value.size());
  out += r.value;
  out.push_back(static_cast<char>(r.tail_hi));
  out.push_back(static_cast<char>(r.tail_lo));
  out.push_back(static_cast<char>(r.status));
  return out;
}

Decoded<KvpRequest> DecodeKvpRequest(std::string_view b) {
  if (b.size() < 4) return Decoded<KvpRequest>::More();
  const size_t length = GetU16(b, 2);
  if (length < 3)
    return Decoded<KvpRequest>::Fail(MakeError(ErrorCode::kParse, "request length field too small"),
                                     b.size());
  if (b.size() < 4 + length) return Decoded<KvpRequest>::More();
  const std::string_view body = b.substr(4, length);
  KvpRequest r;
  r.id = GetU16(b, 0);
  const uint8_t fn = static_cast<uint8_t>(body[0]);
  if (fn > 1)
    return Decoded<KvpRequest>::Fail(
        MakeError(ErrorCode::kParse, "unknown function " + std::to_string(fn)), 4 + length);
  r.function = static_cast<KvpFunction>(fn);
  const size_t name_len = GetU16(body, 1);
  if (3 + name_len > body.size()) {
    return Decoded<KvpRequest>::Fail(
        MakeError(ErrorCode::kParse, "name length exceeds the message"), 4 + length);
  }
  r.name = std::string(body.substr(3, name_len));
  const size_t rest = 3 + name_len;
  if (r.function == KvpFunction::kWrite) {
    if (rest + 2 > body.size()) {
      return Decoded<KvpRequest>::Fail(MakeError(ErrorCode::kParse, "write without value length"),
                                       4 + length);
    }
    const size_t value_len = GetU16(body, rest);
    if (rest + 2 + value_len != body.size()) {
      return Decoded<KvpRequest>::Fail(
          MakeError(ErrorCode::kParse, "value length disagrees with the message length"),
          4 + length);
    }
    r.value = std::string(body.substr(rest + 2, value_len));
  } else if (rest != body.size()) {
    return Decoded<KvpRequest>::Fail(
        MakeError(ErrorCode::kParse, "read request with trailing bytes"), 4 + length);
  }
  return Decoded<KvpRequest>::Done(std::move(r), 4 + length);
}

Decoded<KvpReply> DecodeKvpReply(std::string_view b, uint16_t expected_id,
                                 KvpFunction expected_function) {
  using D = Decoded<KvpReply>;
  if (b.size() >= 2 && GetU16(b, 0) != expected_id) {
    return D::Fail(
        Malformed(Format(DRILLCAL_TEXT("message id %u instead of %u"),
                         static_cast<unsigned>(GetU16(b, 0)), static_cast<unsigned>(expected_id)),
                  b),
        b.size());
  }
  if (b.size() < 5) return D::More();
  const size_t length = GetU16(b, 2);
  if (length < 3)
    return D::Fail(Malformed(Format(DRILLCAL_TEXT("length field %zu is too small"), length), b),
                   b.size());
  if (static_cast<uint8_t>(b[4]) != static_cast<uint8_t>(expected_function)) {
    return D::Fail(
        Malformed(Format(DRILLCAL_TEXT("function %d instead of %d"), static_cast<uint8_t>(b[4]),
                         static_cast<int>(expected_function)),
                  b),
        b.size());
  }
  if (b.size() < 7) return D::More();
  // The value length decides which convention the length field follows.
  const size_t value_len = GetU16(b, 5);
  if (length != 1 + 2 + value_len + 3 && length != 1 + 2 + value_len) {
    return D::Fail(
        Malformed(Format(DRILLCAL_TEXT("value length %zu disagrees with message length %zu (with "
                                       "or without the 3-byte tail counted)"),
                         value_len, length),
                  b),
        b.size());
  }
  const size_t tail = 7 + value_len;
  const size_t total = tail + 3;
  if (b.size() < total) return D::More();
  KvpReply r;
  r.id = expected_id;
  r.function = static_cast<uint8_t>(b[4]);
  r.value = std::string(b.substr(7, value_len));
  r.tail_hi = static_cast<uint8_t>(b[tail]);
  r.tail_lo = static_cast<uint8_t>(b[tail + 1]);
  r.status = static_cast<uint8_t>(b[tail + 2]);
  r.length =
      length == 1 + 2 + value_len ? KvpReplyLength::kWithoutTail : KvpReplyLength::kCountsTail;
  // 00 01 01 (OK), 00 01 00 or 00 00 00 (failed); anything else means the framing is lost.
  const bool known_tail =
      r.tail_hi == 0 && (r.tail_lo == 1 ? r.status <= 1 : r.tail_lo == 0 && r.status == 0);
  if (!known_tail) {
    return D::Fail(
        Malformed(Format(DRILLCAL_TEXT("reply tail %s instead of 00 01 01, 00 01 00 or 00 00 00"),
                         HexBytes(b.substr(tail, 3)).c_str()),
                  b),
        total);
  }
  return D::Done(std::move(r), total);
}

}  // namespace drillcal::devices
