#!/bin/bash
# Time a pile run with and without the aggregate computes (every 1000 steps).
#   bench/compute_cost/run.sh [N_AGG] [R_AGG_IN_r]   (defaults: 40 12)
# AGGJKR_BIN: the build to time (default build/bin)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
bin=${AGGJKR_BIN:-$top/build/bin}
lmp=$bin/lmp
nagg=${1:-40}
ragg=${2:-12}
build=$bin/aggjkr-build
tmp=$(mktemp -d)
"$build" pile --n-agg "$nagg" --r-agg "$ragg" --box 6 --seed 1 --out "$tmp/pile.data"
ragg_m=$(awk -v n="$ragg" 'BEGIN {printf "%.6e", n * 1e-7}')
for c in 0 1 0 1; do
  t=$(cd "$tmp" && OMP_NUM_THREADS=1 "$lmp" -nocite -log none -in "$here/in.compute_cost" \
    -var data pile.data -var ragg "$ragg_m" -var computes $c -var potentials "$top/potentials" |
    sed -n 's/^Loop time of \([0-9.e+-]*\) on.*/\1/p')
  echo "computes=$c loop_time=$t s"
done
rm -rf "$tmp"
