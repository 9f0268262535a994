#include "core/auth/password_hash.h"

#include "core/common/text.h"

#include <sodium.h>

namespace drillcal::auth {
namespace {

bool SodiumReady() {
  static const bool ready = sodium_init() >= 0;  // thread-safe; may be called more than once
  return ready;
}

}  // namespace

Result<std::string> HashPassword(const std::string& password) {
  if (!SodiumReady())
    return MakeError(ErrorCode::kInternal, DRILLCAL_TEXT("libsodium could not be initialised."));
  char out[crypto_pwhash_STRBYTES];
  if (crypto_pwhash_str(out, password.data(), password.size(), crypto_pwhash_OPSLIMIT_INTERACTIVE,
                        crypto_pwhash_MEMLIMIT_INTERACTIVE) != 0)
    return MakeError(
        ErrorCode::kInternal,
        DRILLCAL_TEXT("The password could not be hashed (argon2id needs 64 MiB of memory)."));
  return std::string(out);
}

bool VerifyPassword(const std::string& hash, const std::string& password) {
  if (!SodiumReady() || !LooksLikeArgon2id(hash) || hash.size() >= crypto_pwhash_STRBYTES)
    return false;
  return crypto_pwhash_str_verify(hash.c_str(), password.data(), password.size()) == 0;
}

bool LooksLikeArgon2id(const std::string& hash) {
  return hash.rfind("$argon2id$", 0) == 0 && hash.size() < crypto_pwhash_STRBYTES;
}

std::string PasswordProblem(const std::string& password) {
  std::size_t chars = 0;  // UTF-8 code points
  for (unsigned char c : password) {
    if (c < 0x20 || c == 0x7f)
      return DRILLCAL_TEXT("A password may not contain control characters.");
    if ((c & 0xc0) != 0x80) ++chars;
  }
  if (chars < 8) return DRILLCAL_TEXT("A password needs at least 8 characters.");
  return {};
}

}  // namespace drillcal::auth
