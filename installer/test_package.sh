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
dpkg-deb --info "$deb" | sed -n '/Depends/p'
dpkg-deb --info "$deb" | grep -q '^ Depends:' || { echo "FAIL: no runtime dependencies declared"; exit 1; }
dpkg -x "$deb" "$root/fs"
for f in usr/bin/drillcal-cli usr/share/doc/drillcal/README.md usr/share/doc/drillcal/LICENSE; do
  [ -e "$root/fs/$f" ] || { echo "FAIL: $f missing from the package"; exit 1; }
done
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
