// Cognex In-Sight Native Mode replies (devices/camera/insight_codec.h) on any bytes: login prompts,
// the login result, status lines and the RB/RI image reply (InSightImageDecoder), whose BMP is
// then decoded as the camera client does. The first input byte sets the chunk size (1..64) in
// which the image reply is also fed as it would arrive from the socket.
// Invariants: consumed never exceeds the input; fed in chunks, the image decoder gives the same
// image as fed at once whenever it succeeds; a decoded image has the size its BMP header gives and
// re-encoded with EncodeInSightImageReply decodes to the same bytes.

#include "devices/camera/bmp_codec.h"
#include "devices/camera/insight_codec.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using namespace drillcal;
using namespace drillcal::devices;

template <typename T>
void CheckConsumed(const Decoded<T>& d, std::string_view bytes) {
  if (d.complete()) FUZZ_CHECK(d.consumed <= bytes.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const size_t chunk = 1 + data[0] % 64;
  const std::string_view bytes = fuzz::AsView(data + 1, size - 1);

  CheckConsumed(DecodeInSightPrompt(bytes, "User:"), bytes);
  CheckConsumed(DecodeInSightPrompt(bytes, "Password:"), bytes);
  CheckConsumed(DecodeInSightLoginResult(bytes), bytes);
  auto status = DecodeInSightStatus(bytes, "SW8");
  CheckConsumed(status, bytes);
  if (status.complete() && status.result->ok()) FUZZ_CHECK(status.result->value() == 1);

  InSightImageDecoder whole;
  auto image = whole.Feed(bytes);
  CheckConsumed(image, bytes);

  InSightImageDecoder pieces;
  Decoded<std::string> fed = Decoded<std::string>::More();
  for (size_t n = std::min(chunk, bytes.size());; n = std::min(n + chunk, bytes.size())) {
    fed = pieces.Feed(bytes.substr(0, n));
    if (fed.complete() || n == bytes.size()) break;
  }
  CheckConsumed(fed, bytes);
  if (fed.complete() && fed.result->ok()) {
    FUZZ_CHECK(image.complete() && image.result->ok());
    FUZZ_CHECK(image.result->value() == fed.result->value());
    FUZZ_CHECK(image.consumed == fed.consumed);
  }

  if (image.complete() && image.result->ok()) {
    const std::string& bmp = image.result->value();
    FUZZ_CHECK(bmp.size() >= 54 && bmp[0] == 'B' && bmp[1] == 'M');
    auto info = ReadBmpInfo(bmp);
    if (info.ok()) FUZZ_CHECK(info->file_size == bmp.size());
    InSightImageDecoder again;
    auto re = again.Feed(EncodeInSightImageReply(bmp));
    FUZZ_CHECK(re.complete() && re.result->ok() && re.result->value() == bmp);
    auto mat = DecodeBmp(bmp);
    if (mat.ok()) FUZZ_CHECK(mat->cols == info->width && mat->rows == info->height);
  }
  return 0;
}
