#pragma once
// KUKAVARPROXY framing (pure, no Qt). All integers are big-endian u16.
// Request: id, length of the rest, function (0 read, 1 write), name length + name,
//          [write: value length + value].
// Reply:   id, length of the rest, function, value length + value, then 00 01 <status>
//          (status 1 = OK, 0 = failed; a write echoes the value).
// Servers differ: the reply's length field counts the 3-byte tail in some (the capture from a
// real controller) and not in others, and a failure tail is 00 01 00 in some and 00 00 00 in
// others. The decoder accepts all four combinations.

#include "core/common/result.h"
#include "devices/common/decoded.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace drillcal::devices {

// KUKAVARPROXY function codes.
enum class KvpFunction : uint8_t { kRead = 0, kWrite = 1 };

// How a server fills the reply's length field.
enum class KvpReplyLength {
  kCountsTail,   // 1 + 2 + value + 3 (the capture from a real controller)
  kWithoutTail,  // 1 + 2 + value (the tail follows, uncounted)
};

// One request to the proxy.
struct KvpRequest {
  uint16_t id = 0;
  KvpFunction function = KvpFunction::kRead;
  std::string name;   // KRL variable, e.g. "$POS_ACT" or "BASE_DATA[3]"
  std::string value;  // written value (writes only)
};

// One reply from the proxy.
struct KvpReply {
  uint16_t id = 0;
  uint8_t function = 0;
  std::string value;
  uint8_t tail_hi = 0, tail_lo = 1;  // the two bytes before the status (00 01 in every capture)
  uint8_t status = 0;                // 1 = OK, 0 = failed
  KvpReplyLength length = KvpReplyLength::kCountsTail;  // as the server filled the length field
  bool ok() const { return status == 1; }
};

// Largest name or value the framing can carry (the u16 length field minus the other fields).
inline constexpr size_t kKvpMaxPayload = 65535 - 8;

// Encodes a request; an error if the name is empty or too long or the value too long.
Result<std::string> EncodeKvpRequest(const KvpRequest& request);

// Encodes a reply (used by the simulator).
std::string EncodeKvpReply(const KvpReply& reply);

// Decodes a request from the start of `bytes` (used by the simulator).
Decoded<KvpRequest> DecodeKvpRequest(std::string_view bytes);

// Decodes the reply to the request with id `expected_id` and function `expected_function` from the
// start of `bytes`; loops over the full u16 length (replies may exceed 255 bytes). Both length
// conventions are accepted (the value length decides which one the server used); the tail must be
// 00 01 <status> or 00 00 00 (failed). A wrong id or function, length fields that fit neither
// convention, or another tail is a parse error as soon as the bytes show it.
Decoded<KvpReply> DecodeKvpReply(std::string_view bytes, uint16_t expected_id,
                                 KvpFunction expected_function);

}  // namespace drillcal::devices
