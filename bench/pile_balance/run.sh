#!/bin/bash
# Load balance of the pile deck at its own restart states, on 2, 4 and 8
# ranks (oversubscribed is fine: only counts are measured).
#   bench/pile_balance/run.sh RUNDIR RAGG [STEPS] [RANKS...]
# RUNDIR holds pile.restart.STEP files of examples/pile-compression; RAGG is
# r_agg in grain radii. Each restart is resumed with the deck for STEPS
# (default 2000) steps, re-partitioned every 500 steps as the deck does
# every balance_every steps. Prints, from LAMMPS's own counts, the grains per
# rank at the end (Nlocal max / ave) and the largest imbalance just before a
# re-partitioning (fix balance, f_balance[3] in totals.txt); and, for
# comparison, Nlocal max / ave of LAMMPS's static grid for the same state
# (read_restart and run 0, no balancing). PROCS="1 1 *" (for instance)
# sets the deck's processor grid.
# TAU: the squeeze time scale the restart files were written with (the
# wall fix refuses another one)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
run=$(cd "${1:?usage: run.sh RUNDIR RAGG [STEPS] [RANKS...]}" && pwd)
ragg=${2:?r_agg in grain radii}
steps=${3:-2000}
shift 3 2>/dev/null || shift $#
ranks=${*:-2 4 8}
bin=${AGGJKR_BIN:-$top/build/bin}   # the build to time (lmp, aggjkr-build)
[ -z "${LMP:-}" ] || { echo "$0: LMP is not read: AGGJKR_BIN names the build to run (a directory with lmp and aggjkr-build)" >&2; exit 1; }
lmp=$bin/lmp
static=$(mktemp)
cat > "$static" <<DECK
read_restart \${restart}
fix mol all property/atom mol ghost yes
comm_modify vel yes
neighbor 2e-8 bin
pair_style aggjkr
pair_coeff * * $top/potentials/ice.aggjkr ice
run 0
DECK
printf "%10s %8s %6s %10s %10s %12s %12s\n" step phi ranks max/ave max_before Nlocal_ave static_grid
for f in $(ls "$run"/pile.restart.* | sort -t. -k3 -n); do
  step=${f##*.}
  for n in $ranks; do
    set_launch "$n"
    w=$(mktemp -d)
    (cd "$w" && OMP_NUM_THREADS=1 stdbuf -o0 "${launch[@]}" \
      "$lmp" -nocite -log log.lammps -in "$top/examples/pile-compression/in.pile-compression" \
      -var restart "$f" -var ragg "$ragg" -var steps "$steps" -var every 500 \
      -var balance_every 500 -var snapshots 100000000 -var phi_end 0.99 \
      -var potentials "$top/potentials" ${TAU:+-var tau "$TAU"} ${PROCS:+-var procs "$PROCS"} > screen.txt 2>&1) ||
      { tail -5 "$w/screen.txt"; exit 1; }
    (cd "$w" && OMP_NUM_THREADS=1 "${launch[@]}" "$lmp" \
      -nocite -log static.log -in "$static" -var restart "$f" > /dev/null 2>&1) || { tail -5 "$w/static.log"; exit 1; }
    st=$(awk '/^Nlocal:/ {printf "%.3f", $4 / $2}' "$w/static.log")
    awk -v step="$step" -v n="$n" -v tot="$w/totals.txt" -v cur="$w/compression.txt" -v st="$st" '
      /^Nlocal:/ {ave = $2; max = $4}
      END {
        while ((getline l < tot) > 0) if (l !~ /^#/) { split(l, a); if (a[10] > before) before = a[10] }
        while ((getline l < cur) > 0) if (l !~ /^#/) { split(l, b); phi = b[4] }
        printf "%10d %8.4f %6d %10.3f %10.3f %12.0f %12s\n", step, phi, n, max / ave, before, ave, st
      }' "$w/log.lammps"
    rm -rf "$w"
  done
done
rm -f "$static"
