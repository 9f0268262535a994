#include "devices/camera/insight_codec.h"

#include "devices/camera/bmp_codec.h"

#include <catch2/catch.hpp>

using namespace drillcal;
using namespace drillcal::devices;

namespace {

// Table-driven CRC-16/XMODEM, written independently of the bitwise one under test.
uint16_t TableCrc(const std::string& s) {
  static uint16_t table[256];
  static bool init = false;
  if (!init) {
    for (int i = 0; i < 256; ++i) {
      uint16_t c = static_cast<uint16_t>(i << 8);
      for (int k = 0; k < 8; ++k)
        c = (c & 0x8000) ? static_cast<uint16_t>((c << 1) ^ 0x1021) : static_cast<uint16_t>(c << 1);
      table[i] = c;
    }
    init = true;
  }
  uint16_t crc = 0;
  for (unsigned char b : s)
    crc = static_cast<uint16_t>((crc << 8) ^ table[((crc >> 8) ^ b) & 0xff]);
  return crc;
}

std::string SampleBmp(int w = 13, int h = 5) {
  cv::Mat img(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at<uint8_t>(y, x) = static_cast<uint8_t>((x * 7 + y * 31) & 0xff);
  return *EncodeBmpGray8(img);
}

Decoded<std::string> DecodeAll(const std::string& reply) {
  InSightImageDecoder d;
  return d.Feed(reply);
}

}  // namespace

TEST_CASE("In-Sight CRC-16 is CRC-16/XMODEM (poly 0x1021, init 0)") {
  CHECK(InSightCrc16("123456789") == 0x31C3);
  CHECK(InSightCrc16("") == 0);
  CHECK(InSightCrc16("424D") == TableCrc("424D"));
  const std::string long_text(5000, 'F');
  CHECK(InSightCrc16(long_text) == TableCrc(long_text));
}

TEST_CASE("In-Sight RB reply layout: status, size, 80-character hex lines, checksum") {
  const std::string bmp = SampleBmp();
  const std::string reply = EncodeInSightImageReply(bmp);
  const std::string head = "1\r\n" + std::to_string(bmp.size()) + "\r\n";
  REQUIRE(reply.rfind(head, 0) == 0);
  std::string hex;
  size_t pos = head.size();
  int lines = 0;
  while (hex.size() < 2 * bmp.size()) {
    const size_t eol = reply.find("\r\n", pos);
    const std::string line = reply.substr(pos, eol - pos);
    CHECK(line.size() == std::min<size_t>(80, 2 * bmp.size() - hex.size()));
    hex += line;
    pos = eol + 2;
    ++lines;
  }
  CHECK(hex.substr(0, 4) == "424D");
  char crc[8];
  std::snprintf(crc, sizeof(crc), "%04X", TableCrc(hex));
  CHECK(reply.substr(pos) == std::string(crc) + "\r\n");
  CHECK(lines == static_cast<int>((2 * bmp.size() + 79) / 80));
}

TEST_CASE("In-Sight RB reply decodes whole and byte by byte") {
  const std::string bmp = SampleBmp(31, 9);
  const std::string reply = EncodeInSightImageReply(bmp);
  auto whole = DecodeAll(reply);
  REQUIRE(whole.complete());
  REQUIRE(whole.result->ok());
  CHECK(whole.result->value() == bmp);
  CHECK(whole.consumed == reply.size());
  InSightImageDecoder inc;
  Decoded<std::string> d;
  for (size_t n = 1; n <= reply.size(); ++n) {
    d = inc.Feed(std::string_view(reply).substr(0, n));
    if (n < reply.size()) {
      REQUIRE_FALSE(d.complete());
    }
  }
  REQUIRE(d.complete());
  CHECK(d.result->value() == bmp);
  auto img = DecodeBmp(d.result->value());
  REQUIRE(img.ok());
  CHECK(img->at<uint8_t>(8, 30) == static_cast<uint8_t>((30 * 7 + 8 * 31) & 0xff));
}

TEST_CASE("In-Sight image size comes from the BMP header, not the size line") {
  const std::string bmp = SampleBmp();
  std::string reply = EncodeInSightImageReply(bmp);
  const std::string size_line = std::to_string(bmp.size());
  reply.replace(3, size_line.size(),
                std::to_string(bmp.size() * 2));  // hex-character count variant
  auto d = DecodeAll(reply);
  REQUIRE(d.complete());
  REQUIRE(d.result->ok());
  CHECK(d.result->value() == bmp);
  // Lower-case hex is accepted too (the CRC is over the characters as sent).
  std::string lower = "1\r\n" + size_line + "\r\n";
  std::string hex;
  for (unsigned char b : bmp) {
    char two[3];
    std::snprintf(two, sizeof(two), "%02x", b);
    hex += two;
  }
  lower += hex + "\r\n";
  char crc[8];
  std::snprintf(crc, sizeof(crc), "%04x", TableCrc(hex));
  lower += std::string(crc) + "\r\n";
  auto l = DecodeAll(lower);
  REQUIRE(l.complete());
  REQUIRE(l.result->ok());
  CHECK(l.result->value() == bmp);
}

TEST_CASE("In-Sight corrupted images are rejected with the right category") {
  const std::string bmp = SampleBmp();
  const std::string good = EncodeInSightImageReply(bmp);
  std::string flipped = good;
  flipped[good.find("\r\n", 3) + 2 + 20] ^= 1;  // one hex digit changed (stays hex: '0'<->'1' etc.)
  auto c = DecodeAll(flipped);
  REQUIRE(c.complete());
  REQUIRE_FALSE(c.result->ok());
  CHECK((c.result->error().code == ErrorCode::kCorrupt ||
         c.result->error().code == ErrorCode::kParse));
  std::string nonhex = good;
  nonhex[good.find("\r\n", 3) + 2 + 10] = 'G';
  CHECK(DecodeAll(nonhex).result->error().code == ErrorCode::kParse);
  CHECK(DecodeAll("1\r\n10\r\n0000\r\n").result->error().code == ErrorCode::kParse);  // not BM
  CHECK(DecodeAll("1\r\nabc\r\n").result->error().code == ErrorCode::kParse);
  auto bad_crc_line = DecodeAll(good.substr(0, good.size() - 6) + "XYZW\r\n");
  REQUIRE(bad_crc_line.complete());
  CHECK_FALSE(bad_crc_line.result->ok());
  // An implausible BMP size in the header.
  CHECK(DecodeAll("1\r\n1\r\n424DFFFFFFFF\r\n").result->error().code == ErrorCode::kParse);
}

TEST_CASE("In-Sight status replies: failures name the status code") {
  auto ok = DecodeInSightStatus("1\r\n", "SW8");
  REQUIRE(ok.complete());
  CHECK(ok.result->value() == 1);
  for (auto [line, code] :
       {std::pair{"0\r\n", "status 0"}, std::pair{"-6\r\n", "status -6"}, std::pair{"-4\r\n", "-4"},
        std::pair{"-2\r\n", "-2"}, std::pair{"-9\r\n", "-9"}}) {
    auto d = DecodeInSightStatus(line, "SW8");
    INFO(line);
    REQUIRE(d.complete());
    REQUIRE_FALSE(d.result->ok());
    CHECK(d.result->error().code == ErrorCode::kDevice);
    CHECK(d.result->error().message.find(code) != std::string::npos);
  }
  CHECK_FALSE(DecodeInSightStatus("-", "SW8").complete());
  CHECK(DecodeInSightStatus("Welcome", "SW8").result->error().code == ErrorCode::kParse);
  InSightImageDecoder rb;
  auto refused = rb.Feed("-6\r\n");
  REQUIRE(refused.complete());
  CHECK(refused.result->error().message.find("Full Access") != std::string::npos);
}

TEST_CASE("In-Sight login prompts have no line end and may arrive in pieces") {
  const std::string greeting = "Welcome to In-Sight(TM) 5403 Session 0\r\nUser: ";
  for (size_t n = 0; n < greeting.size() - 2; ++n) {
    INFO(n);
    CHECK_FALSE(DecodeInSightPrompt(greeting.substr(0, n), "User:").complete());
  }
  auto user = DecodeInSightPrompt(greeting, "User:");
  REQUIRE(user.complete());
  CHECK(user.consumed == greeting.size());
  auto no_space = DecodeInSightPrompt("User:", "User:");
  REQUIRE(no_space.complete());
  CHECK(no_space.consumed == 5);
  CHECK(DecodeInSightPrompt("Password: ", "Password:").complete());
  auto logged = DecodeInSightLoginResult(" User Logged In\r\n");
  REQUIRE(logged.complete());
  CHECK(logged.result->ok());
  auto refused = DecodeInSightLoginResult("Invalid Password\r\nUser: ");
  REQUIRE(refused.complete());
  REQUIRE_FALSE(refused.result->ok());
  CHECK(refused.result->error().message.find("password") != std::string::npos);
  CHECK(DecodeInSightPrompt(std::string(3000, 'x'), "User:").complete());
  CHECK(EncodeInSightCommand("SW8") == "SW8\r\n");
}

TEST_CASE("In-Sight size line: bytes and hex characters accepted, anything else an error") {
  const std::string bmp = SampleBmp(31, 9);
  CHECK(InSightSizeLine(bmp.size(), InSightSizeUnit::kBytes) == std::to_string(bmp.size()));
  CHECK(InSightSizeLine(bmp.size(), InSightSizeUnit::kHexChars) == std::to_string(2 * bmp.size()));
  for (auto unit : {InSightSizeUnit::kBytes, InSightSizeUnit::kHexChars}) {
    const std::string reply = EncodeInSightImageReply(bmp, unit);
    CHECK(reply.rfind("1\r\n" + InSightSizeLine(bmp.size(), unit) + "\r\n", 0) == 0);
    InSightImageDecoder inc;
    Decoded<std::string> d;
    for (size_t n = 1; n <= reply.size() && !d.complete(); ++n)
      d = inc.Feed(std::string_view(reply).substr(0, n));
    REQUIRE(d.complete());
    REQUIRE(d.result->ok());
    CHECK(d.result->value() == bmp);
    CHECK(d.consumed == reply.size());
  }
  for (size_t wrong : {bmp.size() - 1, bmp.size() + 1, 2 * bmp.size() + 2, bmp.size() / 2,
                       size_t{0}, 4 * bmp.size()}) {
    INFO(wrong);
    auto d = DecodeAll(EncodeInSightImageReply(bmp, std::to_string(wrong)));
    REQUIRE(d.complete());
    REQUIRE_FALSE(d.result->ok());
    CHECK(d.result->error().code == ErrorCode::kParse);
    CHECK(d.result->error().message.find(
              "size line says " + std::to_string(wrong) + ", which is neither the BMP header's " +
              std::to_string(bmp.size()) + " bytes") != std::string::npos);
  }
  // The mismatch is reported as soon as the BMP header has arrived, not after the whole image.
  const std::string wrong = EncodeInSightImageReply(bmp, std::to_string(bmp.size() + 7));
  const size_t header_end = wrong.find("\r\n", 3) + 2 + 12;
  CHECK(DecodeAll(wrong.substr(0, header_end)).complete());
  CHECK_FALSE(DecodeAll(wrong.substr(0, header_end - 1)).complete());
  for (const char* text : {"12AB?", "", "-5", "1 2", "0x40", "99999999999999999999999"}) {
    INFO(text);
    auto d = DecodeAll(EncodeInSightImageReply(bmp, text));
    REQUIRE(d.complete());
    REQUIRE_FALSE(d.result->ok());
    CHECK(d.result->error().message.find("the image size line is not a number") !=
          std::string::npos);
  }
}

TEST_CASE("In-Sight truncated image data is an error, never a wait for more") {
  const std::string bmp = SampleBmp(31, 9);
  for (size_t keep : {size_t{3}, size_t{20}, size_t{40}, size_t{41}, size_t{200}, bmp.size() - 1}) {
    for (auto unit : {InSightSizeUnit::kBytes, InSightSizeUnit::kHexChars}) {
      INFO(keep);
      // The size line and the BMP header give the full size; the data and CRC stop early.
      const std::string reply = EncodeInSightImageReply(std::string_view(bmp).substr(0, keep),
                                                        InSightSizeLine(bmp.size(), unit));
      InSightImageDecoder inc;
      Decoded<std::string> d;
      for (size_t n = 1; n <= reply.size() && !d.complete(); ++n)
        d = inc.Feed(std::string_view(reply).substr(0, n));
      REQUIRE(d.complete());
      REQUIRE_FALSE(d.result->ok());
      CHECK(d.result->error().code == ErrorCode::kParse);
      INFO(d.result->error().message);
      CHECK((d.result->error().message.find("the image is truncated") != std::string::npos ||
             d.result->error().message.find("neither the BMP header's") != std::string::npos ||
             d.result->error().message.find("not a BMP") != std::string::npos));
      if (keep >= 20) CHECK(d.result->error().message.find("the image is truncated") == 0);
    }
  }
  // One unbroken hex line (no 80-character lines) still decodes.
  std::string hex;
  for (unsigned char b : bmp) {
    char two[3];
    std::snprintf(two, sizeof(two), "%02X", b);
    hex += two;
  }
  char crc[8];
  std::snprintf(crc, sizeof(crc), "%04X", TableCrc(hex));
  auto one = DecodeAll("1\r\n" + std::to_string(bmp.size()) + "\r\n" + hex + "\r\n" + crc + "\r\n");
  REQUIRE(one.complete());
  REQUIRE(one.result->ok());
  CHECK(one.result->value() == bmp);
}

TEST_CASE("In-Sight login: welcome line optional, prompts joined with other text, bad input") {
  // Without the welcome line, joined with an echo, after blank lines.
  CHECK(DecodeInSightPrompt("User: ", "User:").consumed == 6);
  auto echoed = DecodeInSightPrompt("admin\r\nPassword: ", "Password:");
  REQUIRE(echoed.complete());
  CHECK(echoed.result->ok());
  CHECK(echoed.consumed == 17);
  CHECK(DecodeInSightPrompt("\r\n\r\nWelcome to In-Sight(tm) 5403 Session 7\r\nUser:", "User:")
            .result->ok());
  // The space after a prompt arriving with the next step's text.
  auto logged = DecodeInSightLoginResult(" \r\nUser Logged In\r\n");
  REQUIRE(logged.complete());
  CHECK(logged.result->ok());
  CHECK(logged.consumed == 19);
  for (const std::string part : {"User", "User Log", "User Logged In", "User Logged In\r"}) {
    INFO(part);
    CHECK_FALSE(DecodeInSightLoginResult(part).complete());
  }
  // Binary bytes instead of a prompt fail at once, whatever the prompt.
  for (const char* prompt : {"User:", "Password:"}) {
    auto g = DecodeInSightPrompt(std::string("\xFF\xFE\x13garbage"), prompt);
    REQUIRE(g.complete());
    CHECK(g.result->error().code == ErrorCode::kParse);
    CHECK(g.result->error().message.find("binary bytes instead of the '" + std::string(prompt) +
                                         "' prompt") != std::string::npos);
  }
  // Text that goes on for lines without a prompt.
  std::string lines;
  for (int i = 0; i < 9; ++i) lines += "HTTP/1.1 400 Bad Request\r\n";
  auto many = DecodeInSightPrompt(lines, "User:");
  REQUIRE(many.complete());
  CHECK(many.result->error().message.find("9 lines but no 'User:' prompt") != std::string::npos);
  CHECK_FALSE(DecodeInSightPrompt(lines.substr(0, 8 * 26), "User:").complete());
  // A new User: prompt instead of Password: refuses the user name.
  auto user = DecodeInSightPrompt("Unknown user\r\nUser: ", "Password:");
  REQUIRE(user.complete());
  CHECK(user.result->error().code == ErrorCode::kDevice);
  CHECK(user.result->error().message.find("refused the user name") != std::string::npos);
  // Refusals: a message line, a bare new prompt; a binary answer is garbage.
  auto bare = DecodeInSightLoginResult("User: ");
  REQUIRE(bare.complete());
  CHECK(bare.result->error().code == ErrorCode::kDevice);
  CHECK(bare.result->error().message.find("asked for the user name again") != std::string::npos);
  auto denied = DecodeInSightLoginResult("Access Denied\r\n");
  REQUIRE(denied.complete());
  CHECK(denied.result->error().message.find("'Access Denied'") != std::string::npos);
  auto binary = DecodeInSightLoginResult(std::string("\xFF\xFE\x13garbage#~\x7F\r\n"));
  REQUIRE(binary.complete());
  CHECK(binary.result->error().code == ErrorCode::kParse);
  CHECK(binary.result->error().message.find("not text") != std::string::npos);
  CHECK(DecodeInSightLoginResult(std::string(1, '\x01')).result->error().code == ErrorCode::kParse);
}
