#!/bin/bash
# Time a pile run with and without the aggregate computes (every 1000 steps).
#   bench/compute_cost/run.sh [LMP] [N_AGG] [R_AGG_IN_r]   (defaults: build/bin/lmp 40 12)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
lmp=${1:-$top/build/bin/lmp}
nagg=${2:-40}
ragg=${3:-12}
build=${AGGJKR_BUILD:-$top/build/bin/aggjkr-build}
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
