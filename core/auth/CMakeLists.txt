# Users, roles and sign-in (docs/ROLES.md): which action needs which role, the user directory
# interface (user_directory.h; core/plant implements it on the plant database), the PC's user
# store (a JSON file through core/codec's field tables), passwords only as libsodium argon2id hashes, the
# lockout after wrong passwords. libsodium (libsodium-dev, found with pkg-config) is linked to this
# module only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
drillcal_core_module(
  NAME auth
  SOURCES roles.cpp password_hash.cpp user_directory.cpp user_store.cpp
  DEPENDS common codec
  PRIVATE_LINK PkgConfig::SODIUM)
