#!/bin/sh
# Obtain a pristine LAMMPS source tree from Debian's source packages and
# unpack it once into a cache; print the tree's path on the last line.
#
# usage: fetch-lammps.sh VERSION CACHE_DIR
#   VERSION    4Feb2025 (Debian 13 "trixie", lammps 20250204+dfsg.1-2)
#              29Sep2021 (Debian 12 "bookworm", lammps 20220106.git7586adbb6a+ds1-2,
#                         LAMMPS 29Sep2021 stable update 2)
#
# The orig tarball is checked against the SHA-256 of the signed Sources
# index (apt-cache showsrc), not against what apt-get source reports: for
# trixie the .dsc may answer 404 while the tarball itself is fine.
set -eu
version=${1:?usage: fetch-lammps.sh VERSION CACHE_DIR}
cache=${2:?usage: fetch-lammps.sh VERSION CACHE_DIR}

case "$version" in
  4Feb2025)  debver=20250204+dfsg.1-2; upver=20250204+dfsg.1; suite=trixie ;;
  29Sep2021) debver=20220106.git7586adbb6a+ds1-2; upver=20220106.git7586adbb6a+ds1; suite=bookworm ;;
  *) echo "error: unknown LAMMPS version '$version'; use 4Feb2025 or 29Sep2021, or give -DLAMMPS_SOURCE_DIR=/path/to/lammps" >&2
     exit 1 ;;
esac
orig="lammps_${upver}.orig.tar.xz"
tree="$cache/lammps-$version"
if [ -f "$tree/.aggjkr-unpacked" ]; then echo "$tree"; exit 0; fi

mkdir -p "$cache/downloads"
exec 9>"$cache/.lock"
flock 9 2>/dev/null || true
if [ -f "$tree/.aggjkr-unpacked" ]; then echo "$tree"; exit 0; fi

command -v apt-cache >/dev/null || {
  echo "error: apt-cache not found: this route needs Debian's source packages; give -DLAMMPS_SOURCE_DIR=/path/to/lammps instead" >&2
  exit 1; }

# the SHA-256 of the orig tarball from the signed index
sha=$(apt-cache showsrc lammps 2>/dev/null | awk -v f="$orig" '
  /^Checksums-Sha256:/ {in_sums = 1; next}
  /^[^ ]/ {in_sums = 0}
  in_sums && $3 == f {print $1; exit}')
if [ -z "$sha" ]; then
  cat >&2 <<MSG
error: apt does not know the Debian source package lammps=$debver.
  Add a deb-src entry for Debian $suite and refresh the lists, e.g. as root:
    printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: $suite\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' > /etc/apt/sources.list.d/aggjkr-$suite-src.sources
    apt-get update
  (./setup.sh does this), or give -DLAMMPS_SOURCE_DIR=/path/to/lammps.
MSG
  exit 1
fi

dl="$cache/downloads"
check() { [ -f "$dl/$orig" ] && echo "$sha  $dl/$orig" | sha256sum -c --status; }
if ! check; then
  rm -f "$dl/$orig"
  # apt-get may fail on the .dsc alone; the tarball's checksum decides
  (cd "$dl" && apt-get source --download-only "lammps=$debver" >&2) || true
  if ! check; then
    echo "error: could not download $orig with a matching SHA-256 ($sha) into $dl" >&2
    exit 1
  fi
fi

tmp="$cache/unpack.$$"
rm -rf "$tmp" && mkdir -p "$tmp"
tar -xJf "$dl/$orig" -C "$tmp"
top=$(ls "$tmp")
[ -f "$tmp/$top/src/version.h" ] || { echo "error: $orig holds no LAMMPS tree" >&2; rm -rf "$tmp"; exit 1; }
rm -rf "$tree"
mv "$tmp/$top" "$tree"
rmdir "$tmp"
echo "$debver" > "$tree/.aggjkr-unpacked"
echo "$tree"
