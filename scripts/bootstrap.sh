#!/usr/bin/env bash
# Installs every Debian 12 package drillcal needs to build, test, package and run.
# Idempotent: when everything is already installed it does nothing (no apt-get update).
set -euo pipefail

PACKAGES=(
  # build
  cmake ninja-build g++ pkg-config file dpkg-dev
  # core
  libeigen3-dev libopencv-dev libceres-dev libsqlite3-dev libsqlitecpp-dev
  nlohmann-json3-dev libcli11-dev libboost-dev
  # core/plant: the plant library's client (libpq, OpenSSL's SHA-256); its tests start a server
  libpq-dev libssl-dev postgresql-15
  # core/auth: the user store's password hashes (argon2id)
  libsodium-dev
  # devices
  qt6-base-dev qt6-serialport-dev libaravis-dev aravis-tools libusb-1.0-0-dev
  # ui
  qt6-charts-dev libqt6opengl6-dev libqt6svg6-dev libvtk9-dev libgl-dev
  qt6-qpa-plugins libgl1-mesa-dri fonts-dejavu-core
  # i18n: Qt Linguist's lupdate/lrelease (translations/*.ts -> .qm) and Qt's own German texts
  qt6-l10n-tools qt6-tools-dev qt6-translations-l10n
  # tests (clang-format-14: the formatting check of scripts/test.sh)
  catch2 xvfb xauth imagemagick clang-format-14
  # tests: the session result JSON against its schema (tests/app/validate_json_schema.py)
  python3 python3-jsonschema
  # tests: the session report PDF's text and pages (tests/report: pdftotext, pdftoppm)
  poppler-utils
  # fuzzing (scripts/fuzz.sh; the normal build only replays the corpora)
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "bootstrap: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "bootstrap: done"
