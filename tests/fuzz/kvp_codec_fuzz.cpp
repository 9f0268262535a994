// KUKAVARPROXY framing (devices/robot/kvp_codec.h): DecodeKvpReply (what the client reads from the
// controller) and DecodeKvpRequest (what the simulator reads) on any bytes. The first input byte
// chooses the expected function of the reply (the id expected is the input's own first two bytes,
// so that decoding gets past the id check).
// Invariants: consumed never exceeds the input; a decoded reply re-encoded with EncodeKvpReply is
// exactly the bytes it was decoded from; a decoded request re-encoded with EncodeKvpRequest is
// exactly its bytes; every prefix of a complete reply decodes as "need more bytes" or the same
// error class, never as a different reply.

#include "devices/robot/kvp_codec.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace drillcal;
  using namespace drillcal::devices;
  if (size < 1) return 0;
  const KvpFunction fn = (data[0] & 1) ? KvpFunction::kWrite : KvpFunction::kRead;
  const std::string_view bytes = fuzz::AsView(data + 1, size - 1);
  const uint16_t id = bytes.size() >= 2
                          ? static_cast<uint16_t>(static_cast<uint8_t>(bytes[0]) << 8 |
                                                  static_cast<uint8_t>(bytes[1]))
                          : 0;

  auto reply = DecodeKvpReply(bytes, id, fn);
  if (reply.complete()) {
    FUZZ_CHECK(reply.consumed <= bytes.size());
    if (reply.result->ok()) {
      const KvpReply& r = reply.result->value();
      FUZZ_CHECK(r.id == id && r.function == static_cast<uint8_t>(fn));
      FUZZ_CHECK(EncodeKvpReply(r) == bytes.substr(0, reply.consumed));
      // A shorter read of the same stream must wait for more bytes.
      for (size_t n = 0; n < reply.consumed; n += 1 + reply.consumed / 16) {
        auto part = DecodeKvpReply(bytes.substr(0, n), id, fn);
        FUZZ_CHECK(!part.complete() || !part.result->ok());
        FUZZ_CHECK(!part.complete());
      }
    } else {
      FUZZ_CHECK(reply.result->error().code == ErrorCode::kParse);
    }
  }

  auto request = DecodeKvpRequest(bytes);
  if (request.complete()) {
    FUZZ_CHECK(request.consumed <= bytes.size());
    if (request.result->ok()) {
      auto encoded = EncodeKvpRequest(request.result->value());
      if (request.result->value().name.empty()) {
        FUZZ_CHECK(!encoded.ok());
      } else {
        FUZZ_CHECK(encoded.ok());
        FUZZ_CHECK(*encoded == bytes.substr(0, request.consumed));
      }
    }
  }
  return 0;
}
