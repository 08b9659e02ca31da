#!/bin/bash
# The aggregate centres: compute agg/contact and agg/velocity (AggregateCentres,
# one pass for masses, centres and velocities) against compute com/chunk +
# vcm/chunk, evaluated every step of 300 on one rank; prints the Output time
# of each case (the evaluations) less that of the run without computes.
#   bench/compute_cost/centres.sh [N_AGG] [R_AGG_IN_r]   (defaults: 40 12)
# AGGJKR_BIN: the build to time (default build/bin)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
bin=${AGGJKR_BIN:-$top/build/bin}
nagg=${1:-40}
ragg=${2:-12}
tmp=$(mktemp -d)
"$bin/aggjkr-build" pile --n-agg "$nagg" --r-agg "$ragg" --box 6 --seed 1 --out "$tmp/pile.data" > /dev/null
ragg_m=$(awk -v n="$ragg" 'BEGIN {printf "%.6e", n * 1e-7}')
for round in 1 2; do
  for c in none comvcm contact velocity; do
    (cd "$tmp" && OMP_NUM_THREADS=1 "$bin/lmp" -nocite -screen none -log "log.$c" \
      -in "$here/in.centres" -var data pile.data -var ragg "$ragg_m" -var case $c \
      -var potentials "$top/potentials")
  done
  base=$(awk '/^Output/ {print $3}' "$tmp/log.none")
  for c in comvcm contact velocity; do
    awk -v c=$c -v b="$base" -v r=$round '/^Output/ {printf "round %d %-9s %.3f ms per evaluation\n", r, c, ($3 - b) / 300 * 1e3}' "$tmp/log.$c"
  done
done
rm -rf "$tmp"
