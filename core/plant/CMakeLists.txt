# The plant-wide library on PostgreSQL (docs/PLANT_LIBRARY.md): schema and migrations, publishing a
# session in one transaction (idempotent on its UUID and content hash), the publish queue and the
# library's list and trend, the plant's users (plant_users.*, an auth::UserDirectory). libpq
# (libpq-dev) and OpenSSL's SHA-256 are linked to this module only.
find_package(PostgreSQL REQUIRED)
find_package(OpenSSL REQUIRED)
drillcal_core_module(
  NAME plant
  SOURCES pg_connection.cpp plant_schema.cpp session_document.cpp publisher.cpp publish_queue.cpp plant_library.cpp
    library_session_file.cpp plant_users.cpp
  DEPENDS common geometry calibration model basedetect codec auth session quality workflow
  PRIVATE_LINK PostgreSQL::PostgreSQL OpenSSL::Crypto)
