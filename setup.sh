#!/bin/bash
# USER-AGGJKR: set everything up on a fresh Debian machine and run.
#
#   ./setup.sh run     install, build, run the main job (small default case)
#   ./setup.sh test    install, build, run every test (default LAMMPS), then
#                      build LAMMPS 29Sep2021 and run every test on it too
#   ./setup.sh build [VERSION]   install and build only (VERSION: 4Feb2025 | 29Sep2021)
#
# Environment: LAMMPS_SOURCE_DIR=/path/to/lammps uses that tree instead of
# Debian's source package; JOBS=N sets the build parallelism.
set -euo pipefail
cd "$(dirname "$0")"
top=$(pwd)
jobs=${JOBS:-$(nproc)}

packages=(build-essential cmake ccache dpkg-dev xz-utils coreutils
  libopenmpi-dev openmpi-bin libfftw3-dev python3-dev python3-numpy python3-scipy
  python3-matplotlib python3-pytest python3-pip python3-setuptools python3-wheel
  libgtest-dev libgmock-dev)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"
  elif command -v sudo >/dev/null; then sudo "$@"
  else
    echo "error: '$*' needs root. Run it as root, or install: ${packages[*]}" >&2
    exit 1
  fi
}

have_sources() {
  # both Debian source packages of LAMMPS known to apt
  local idx
  idx=$(apt-cache showsrc lammps 2>/dev/null || true)
  grep -q "lammps_20250204+dfsg.1.orig.tar.xz" <<<"$idx" &&
    grep -q "lammps_20220106.git7586adbb6a+ds1.orig.tar.xz" <<<"$idx"
}

install_deps() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  local need_update=0
  if [ -z "${LAMMPS_SOURCE_DIR:-}" ] && ! have_sources; then
    echo "== adding deb-src entries for Debian bookworm and trixie (LAMMPS sources)"
    as_root sh -c 'cat > /etc/apt/sources.list.d/aggjkr-lammps-src.sources' <<'EOF'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm trixie
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
    need_update=1
  fi
  if [ ${#missing[@]} -gt 0 ] || [ $need_update -eq 1 ]; then
    echo "== apt-get install ${missing[*]}"
    as_root apt-get update -q
    if [ ${#missing[@]} -gt 0 ]; then
      as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}"
    fi
  fi
}

build() {
  local version=$1 dir=$2
  echo "== building LAMMPS $version with USER-AGGJKR in $dir"
  local start=$SECONDS
  # the logs live in the build directory, never in the source tree
  mkdir -p "$dir"
  cmake -S "$top" -B "$dir" -DAGGJKR_LAMMPS_VERSION="$version" \
    ${LAMMPS_SOURCE_DIR:+-DLAMMPS_SOURCE_DIR="$LAMMPS_SOURCE_DIR"} > "$dir/configure.log" 2>&1 ||
    { cat "$dir/configure.log"; exit 1; }
  cmake --build "$dir" -j "$jobs" > "$dir/build.log" 2>&1 ||
    { grep -E "error|Error" -A3 "$dir/build.log" | head -60; echo "(full log: $dir/build.log)"; exit 1; }
  echo "== built in $((SECONDS - start)) s: $dir/bin/lmp"
}

cmd=${1:-}
case "$cmd" in
  run)
    install_deps
    build 4Feb2025 build
    echo "== main job: single-aggregate compression, r_agg = 16 r (examples/single-aggregate)"
    examples/single-aggregate/run.sh 16 1 2 1e-5
    ;;
  test)
    install_deps
    build 4Feb2025 build
    status=0
    ctest --test-dir build --output-on-failure -j "$jobs" || status=1
    if [ -z "${LAMMPS_SOURCE_DIR:-}" ]; then
      build 29Sep2021 build-29Sep2021
      ctest --test-dir build-29Sep2021 --output-on-failure -j "$jobs" || status=1
    else
      echo "== LAMMPS_SOURCE_DIR is set: skipping the LAMMPS 29Sep2021 build and its tests" \
        "(unset it to test the oldest supported version too)"
    fi
    exit $status
    ;;
  build)
    install_deps
    v=${2:-4Feb2025}
    if [ "$v" = 4Feb2025 ]; then build "$v" build; else build "$v" "build-$v"; fi
    ;;
  *)
    sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
