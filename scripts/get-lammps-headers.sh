#!/bin/sh
# The complete header set of the installed LAMMPS (src/*.h, src/*/*.h and the bundled fmt 7
# in src/fmt), which liblammps-dev does not ship, from the Debian source package of exactly
# the installed version. pair_style microimpact (lammps/) is compiled against it.
#
#   scripts/get-lammps-headers.sh [DEST]     (default /usr/local/src/lammps-headers; root)
#
# Leaves DEST/src and DEST/debian-version (the source version they belong to). Idempotent
# and quick: nothing is done when DEST already holds the headers of the installed version.
# Enables deb-src first (scripts/enable-deb-src.sh); needs liblammps-dev and xz-utils.
set -eu
DEST=${1:-/usr/local/src/lammps-headers}
HERE=$(cd "$(dirname "$0")" && pwd)
VER=$(dpkg-query -W -f='${source:Version}' liblammps-dev)   # e.g. 20220106.git7586adbb6a+ds1-2
if [ -f "$DEST/src/fix_neigh_history.h" ] && [ -f "$DEST/src/fmt/format.h" ] &&
   [ "$(cat "$DEST/debian-version" 2>/dev/null)" = "$VER" ]; then
    exit 0
fi
sh "$HERE/enable-deb-src.sh"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
( cd "$TMP" && apt-get source -qq --download-only "lammps=$VER" 2>&1 | grep -v "unsandboxed" || true )
ls "$TMP"/lammps_*.orig.tar.* > /dev/null
# Debian's patches of this version touch no header: the upstream tarball is exact.
rm -rf "$DEST.new"
mkdir -p "$DEST.new"
tar -xf "$TMP"/lammps_*.orig.tar.* -C "$DEST.new" --strip-components=1 --wildcards '*/src/*.h' '*/src/fmt/*'
echo "$VER" > "$DEST.new/debian-version"
rm -rf "$DEST"
mv "$DEST.new" "$DEST"
echo "get-lammps-headers: headers of LAMMPS $VER in $DEST/src"
