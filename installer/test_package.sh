#!/usr/bin/env bash
# Usage: test_package.sh BUILD_DIR VERSION
# Packages the build tree, unpacks the .deb into a temporary root and checks what is inside.
set -euo pipefail
build=$1
version=$2
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
( cd "$build" && cpack -G DEB -B "$root/pkg" >"$root/cpack.log" 2>&1 ) || { cat "$root/cpack.log"; exit 1; }
deb=$(ls "$root"/pkg/drillcal_*.deb)
echo "package: $(basename "$deb")"
# (Into a variable first: `dpkg-deb | grep -q` under pipefail fails when grep stops reading early.)
info=$(dpkg-deb --info "$deb")
printf '%s\n' "$info" | sed -n '/Depends/p'
printf '%s\n' "$info" | grep '^ Depends:' >/dev/null || { echo "FAIL: no runtime dependencies declared"; exit 1; }
dpkg -x "$deb" "$root/fs"
for f in usr/bin/drillcal-cli usr/share/doc/drillcal/README.md usr/share/doc/drillcal/LICENSE \
         usr/share/doc/drillcal/COMMISSIONING.md usr/share/doc/drillcal/CELL_CONFIG.md \
         usr/share/drillcal/krl/drillcal_move.src usr/share/drillcal/krl/drillcal_move.dat \
         usr/share/drillcal/cell_config_template.json; do
  [ -e "$root/fs/$f" ] || { echo "FAIL: $f missing from the package"; exit 1; }
done
# The template the package carries passes the offline check of the packaged CLI.
"$root/fs/usr/bin/drillcal-cli" cell-config check "$root/fs/usr/share/drillcal/cell_config_template.json" ||
  { echo "FAIL: the packaged cell configuration template does not pass cell-config check"; exit 1; }
# Every shared library an installed binary links directly (ELF NEEDED) belongs to a Debian package
# the .deb declares in Depends (dpkg-shlibdeps); the libraries those load are their packages' own
# dependencies.
depends=$(dpkg-deb -f "$deb" Depends | tr ',' '\n' | sed 's/(.*)//; s/|.*//; s/[[:space:]]//g' | sort -u)
bad=0
for bin in "$root"/fs/usr/bin/*; do
  for needed in $(objdump -p "$bin" | awk '/NEEDED/{print $2}'); do
    lib=$(ldd "$bin" | awk -v n="$needed" '$1 == n && $3 ~ /^\// {print $3}')
    [ -n "$lib" ] || { echo "FAIL: $(basename "$bin") needs $needed, which is not found"; bad=1; continue; }
    pkg=""
    for candidate in "$lib" "$(readlink -f "$lib")" "/usr$lib" "${lib#/usr}"; do
      pkg=$(dpkg -S "$candidate" 2>/dev/null | head -n 1 | cut -d: -f1) && [ -n "$pkg" ] && break
    done
    if [ -z "$pkg" ]; then
      echo "FAIL: $(basename "$bin") loads $lib, which belongs to no Debian package"; bad=1
    elif ! printf '%s\n' "$depends" | grep -qx "$pkg"; then
      echo "FAIL: $(basename "$bin") loads $lib from $pkg, which the package does not declare"; bad=1
    fi
  done
done
[ "$bad" = 0 ] || exit 1
echo "every directly linked library belongs to a declared dependency"
# Optional GUI files: when the GUI is built, the package must carry it with its desktop entry and icon.
if [ -x "$build/bin/drillcal" ]; then
  for f in usr/bin/drillcal usr/share/applications/drillcal.desktop usr/share/icons/hicolor/scalable/apps/drillcal.svg; do
    [ -e "$root/fs/$f" ] || { echo "FAIL: $f missing from the package"; exit 1; }
  done
fi
out=$("$root/fs/usr/bin/drillcal-cli" --version)
echo "packaged binary says: $out"
[ "$out" = "drillcal-cli $version" ] || { echo "FAIL: expected 'drillcal-cli $version'"; exit 1; }
echo PASS
