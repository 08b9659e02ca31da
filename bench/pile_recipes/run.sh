#!/bin/bash
# Per-step cost and memory of the paper-size piles (200 aggregates) with the
# pile deck on this machine: builds each pile, runs STEPS steps on NP ranks,
# prints the loop time, core-us per atom-step, and LAMMPS's memory per rank.
#   bench/pile_recipes/run.sh [R_AGG...] (default: 16 32)   env: NP (2), STEPS (20)
# 64 r (26 M grains) needs about 8 GB per rank on 2 ranks and 4 minutes.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
np=${NP:-2}
steps=${STEPS:-20}
bin=${AGGJKR_BIN:-$top/build/bin}   # the build to time (lmp, aggjkr-build)
[ -z "${LMP:-}" ] || { echo "$0: LMP is not read: AGGJKR_BIN names the build to run (a directory with lmp and aggjkr-build)" >&2; exit 1; }
lmp=$bin/lmp
printf "%6s %10s %8s %10s %14s %16s\n" r_agg grains steps loop_s core-us/a-s MB/rank
for ragg in ${*:-16 32}; do
  w=$(mktemp -d)
  "$bin/aggjkr-build" pile --n-agg 200 --r-agg "$ragg" --seed 1 --out "$w/pile.data" > /dev/null
  (cd "$w" && OMP_NUM_THREADS=1 stdbuf -o0 mpirun --allow-run-as-root -np "$np" "$lmp" -nocite \
    -log log.lammps -in "$top/examples/pile-compression/in.pile-compression" -var data pile.data \
    -var ragg "$ragg" -var steps "$steps" -var every 10 -var snapshots 100000000 \
    -var balance_every 10 -var potentials "$top/potentials" > screen.txt 2>&1) ||
    { tail -5 "$w/screen.txt"; exit 1; }
  line=$(grep "^Loop time of" "$w/log.lammps" | tail -1)
  lt=$(sed -n 's/^Loop time of \([0-9.e+-]*\) on.*/\1/p' <<<"$line")
  atoms=$(sed -n 's/.* steps with \([0-9]*\) atoms/\1/p' <<<"$line")
  mem=$(grep "Per MPI rank memory allocation" "$w/log.lammps" | tail -1 | awk '{print $(NF-1)}')
  awk -v r="$ragg" -v a="$atoms" -v s="$steps" -v t="$lt" -v np="$np" -v m="$mem" 'BEGIN {
    printf "%6d %10d %8d %10.2f %14.4f %16s\n", r, a, s, t, t * np / (s * a) * 1e6, m }'
  rm -rf "$w"
done
