#!/bin/bash
# Parallel efficiency of the pile deck on this machine: one fixed
# compression segment from a restart file, on 1 rank, 2 ranks, and 1 rank
# again (to see drift), each STEPS steps.
#   bench/pile_scaling/run.sh RESTART RAGG [STEPS]
# Efficiency = T(1) / (2 T(2)) with T(1) the mean of the two 1-rank runs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
restart=$(readlink -f "${1:?usage: run.sh RESTART RAGG [STEPS]}")
ragg=${2:?r_agg in grain radii}
steps=${3:-5000}
lmp=${LMP:-$top/build/bin/lmp}
declare -a t
for n in 1 2 1; do
  w=$(mktemp -d)
  (cd "$w" && OMP_NUM_THREADS=1 stdbuf -o0 mpirun --allow-run-as-root -np "$n" "$lmp" -nocite \
    -log log.lammps -in "$top/examples/pile-compression/in.pile-compression" -var restart "$restart" \
    -var ragg "$ragg" -var steps "$steps" -var every 1000 -var snapshots 100000000 \
    -var phi_end 0.99 -var potentials "$top/potentials" > screen.txt 2>&1) || { tail -5 "$w/screen.txt"; exit 1; }
  # the second 'Loop time' line is the main run (the first is the resumed run's 1-step run)
  lt=$(sed -n 's/^Loop time of \([0-9.e+-]*\) on.*/\1/p' "$w/log.lammps" | tail -1)
  atoms=$(sed -n 's/^Loop time of .* steps with \([0-9]*\) atoms/\1/p' "$w/log.lammps" | tail -1)
  echo "ranks=$n loop_time=$lt s for $steps steps of $atoms grains ($(awk -v t="$lt" -v n="$n" -v s="$steps" -v a="$atoms" 'BEGIN {printf "%.4f", t * n / (s * a) * 1e6}') core-us per atom-step)"
  t+=("$lt")
  rm -rf "$w"
done
awk -v a="${t[0]}" -v b="${t[1]}" -v c="${t[2]}" 'BEGIN {
  t1 = (a + c) / 2; printf "speed-up %.3f, parallel efficiency %.1f%% (T1 = %.2f s, mean of %.2f and %.2f; T2 = %.2f s)\n", t1 / b, 100 * t1 / (2 * b), t1, a, c, b }'
