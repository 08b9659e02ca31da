#!/bin/sh
# Register USER-AGGJKR in a LAMMPS source tree, for both of LAMMPS's build
# systems, then build LAMMPS as usual:
#   CMake:  cmake -S LAMMPS/cmake -B build -D PKG_USER-AGGJKR=on ...
#   make:   cd LAMMPS/src && make yes-user-aggjkr && make mpi
#
# usage: install-into-lammps.sh [--link] /path/to/lammps
#   --link  symlink the package instead of copying it (for development)
# Idempotent. Files are rewritten through a temporary copy, so a tree made
# of hard links to a pristine one is never modified in place.
set -eu
mode=copy
if [ "${1:-}" = "--link" ]; then mode=link; shift; fi
if [ $# -ne 1 ]; then
  echo "usage: $0 [--link] /path/to/lammps" >&2
  exit 2
fi
lammps=$1
here=$(cd "$(dirname "$0")" && pwd)
if [ ! -f "$lammps/src/version.h" ] || [ ! -f "$lammps/cmake/CMakeLists.txt" ]; then
  echo "error: '$lammps' is not a LAMMPS source tree (no src/version.h and cmake/CMakeLists.txt)" >&2
  exit 1
fi

dest="$lammps/src/USER-AGGJKR"
if [ "$mode" = link ]; then
  rm -rf "$dest"
  ln -s "$here" "$dest"
else
  if [ -L "$dest" ]; then rm -f "$dest"; fi
  mkdir -p "$dest"
  cp "$here"/*.cpp "$here"/*.h "$here"/Install.sh "$here"/README "$here"/USER-AGGJKR.cmake "$dest"/
fi

# CMake: add the package to the list of standard packages
cml="$lammps/cmake/CMakeLists.txt"
if ! grep -q '^  USER-AGGJKR$' "$cml"; then
  awk '{print} /^set\(STANDARD_PACKAGES$/ {print "  USER-AGGJKR"}' "$cml" > "$cml.aggjkr.tmp"
  grep -q '^  USER-AGGJKR$' "$cml.aggjkr.tmp" || {
    rm -f "$cml.aggjkr.tmp"
    echo "error: no 'set(STANDARD_PACKAGES' list in $cml; add USER-AGGJKR to it by hand" >&2
    exit 1
  }
  rm -f "$cml" && mv "$cml.aggjkr.tmp" "$cml"
fi

# CMake: the package's own compile options, after all sources are known
if ! grep -q 'USER-AGGJKR/USER-AGGJKR.cmake' "$cml"; then
  cp "$cml" "$cml.aggjkr.tmp"
  printf '\n# USER-AGGJKR: per-file compile options of the package\ninclude(${LAMMPS_SOURCE_DIR}/USER-AGGJKR/USER-AGGJKR.cmake OPTIONAL)\n' >> "$cml.aggjkr.tmp"
  rm -f "$cml" && mv "$cml.aggjkr.tmp" "$cml"
fi

# make: add the package to PACKAGE so 'make yes-user-aggjkr' and
# 'make package-status' know it
mk="$lammps/src/Makefile"
if [ -f "$mk" ] && ! grep -q '^	user-aggjkr \\$' "$mk"; then
  awk '{print} /^PACKAGE = \\$/ {print "\tuser-aggjkr \\"}' "$mk" > "$mk.aggjkr.tmp"
  rm -f "$mk" && mv "$mk.aggjkr.tmp" "$mk"
fi
echo "USER-AGGJKR registered in $lammps ($mode)"
