#pragma once

// Password hashes: libsodium's argon2id (crypto_pwhash_str, interactive limits), salted, in the
// self-describing "$argon2id$v=19$m=...,t=...,p=...$salt$hash" text form. Passwords are never
// stored, printed or logged.

#include "core/common/result.h"

#include <string>

namespace drillcal::auth {

// The argon2id hash of `password` (a new random salt each call); kInternal when libsodium fails
// (out of memory).
Result<std::string> HashPassword(const std::string& password);
// True when `password` matches `hash` (false for a malformed hash).
bool VerifyPassword(const std::string& hash, const std::string& password);
// True when `hash` has the argon2id text form HashPassword writes.
bool LooksLikeArgon2id(const std::string& hash);

// Empty when `password` is acceptable, else why not (at least 8 characters, no control
// characters).
std::string PasswordProblem(const std::string& password);

}  // namespace drillcal::auth
