#!/bin/bash
# Speed of the pile deck on this machine over one fixed compression
# segment, for several layouts ranks x threads, in one run.
#   bench/pile_scaling/run.sh (--restart FILE | --data FILE) RAGG [STEPS] [LAYOUTS]
# LAYOUTS (default "1x1 2x1 1x2 1x1"): ranks x OpenMP threads; a layout with
# threads runs with -sf omp. The 1x1 layout runs first and last, to see drift.
# Prints the loop time of each, core-us per atom-step, and the speed-up and
# efficiency of each layout against the mean of the 1x1 runs.
# TAU: the squeeze time scale the restart files were written with (the
# wall fix refuses another one)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
mode=${1:?usage: run.sh (--restart FILE | --data FILE) RAGG [STEPS] [LAYOUTS]}
file=$(readlink -f "${2:?file}")
ragg=${3:?r_agg in grain radii}
steps=${4:-5000}
layouts=${5:-"1x1 2x1 1x2 1x1"}
bin=${AGGJKR_BIN:-$top/build/bin}   # the build to time (lmp, aggjkr-build)
[ -z "${LMP:-}" ] || { echo "$0: LMP is not read: AGGJKR_BIN names the build to run (a directory with lmp and aggjkr-build)" >&2; exit 1; }
lmp=$bin/lmp
. "$top/tools/launch.sh"
case "$mode" in
  --restart) source_var=(-var restart "$file") ;;
  --data) source_var=(-var data "$file") ;;
  *) echo "first argument: --restart or --data" >&2; exit 2 ;;
esac
results=$(mktemp)
for layout in $layouts; do
  np=${layout%x*}; nt=${layout#*x}
  sf=()
  [ "$nt" -gt 1 ] && sf=(-sf omp -pk omp "$nt")
  set_launch "$np" --bind-to none
  w=$(mktemp -d)
  (cd "$w" && OMP_NUM_THREADS=$nt stdbuf -o0 "${launch[@]}" "$lmp" -nocite -log log.lammps "${sf[@]}" \
    -in "$top/examples/pile-compression/in.pile-compression" "${source_var[@]}" \
    -var ragg "$ragg" -var steps "$steps" -var every 1000 -var snapshots 100000000 \
    -var phi_end 0.99 -var potentials "$top/potentials" ${TAU:+-var tau "$TAU"} > screen.txt 2>&1) ||
    { tail -5 "$w/screen.txt"; exit 1; }
  # the last 'Loop time' line is the main run
  line=$(grep "^Loop time of" "$w/log.lammps" | tail -1)
  lt=$(sed -n 's/^Loop time of \([0-9.e+-]*\) on.*/\1/p' <<<"$line")
  atoms=$(sed -n 's/.* steps with \([0-9]*\) atoms/\1/p' <<<"$line")
  echo "$layout $lt $atoms" >> "$results"
  rm -rf "$w"
done
awk -v steps="$steps" '
  {layout[NR] = $1; t[NR] = $2; atoms = $3; if ($1 == "1x1") {t1 += $2; n1++}}
  END {
    t1 /= n1
    printf "%d steps of %d grains; reference 1x1: %.2f s (mean of %d)\n", steps, atoms, t1, n1
    printf "%8s %10s %12s %9s %11s\n", "layout", "loop (s)", "core-us/a-s", "speed-up", "efficiency"
    for (k = 1; k <= NR; k++) {
      split(layout[k], p, "x"); cores = p[1] * p[2]
      printf "%8s %10.2f %12.4f %9.3f %10.1f%%\n", layout[k], t[k], t[k] * cores / (steps * atoms) * 1e6, t1 / t[k], 100 * t1 / (cores * t[k])
    }
  }' "$results"
rm -f "$results"
