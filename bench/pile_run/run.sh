#!/bin/bash
# The real pile run's cost: in.pile-compression resumed from restart files
# of a run (examples/pile-compression/run.sh) for STEPS steps with every
# output and analysis compute of the deck, fix balance and the moving
# wall, on NP ranks. Prints core-us per atom-step and LAMMPS's breakdown.
#   bench/pile_run/run.sh RUNDIR RAGG TAU "STEP [STEP ...]" [NP] [STEPS]
#   e.g. bench/pile_run/run.sh examples/pile-compression/out-r12-s1-t1e-5 12 1e-5 "300000 700000" 2 4000
# AGGJKR_DECK_VARS: further -var settings (e.g. "-var tangential wada" for
# a frictional run's files, or "-var balance_every 5000"); AGGJKR_BIN the
# build to time (default build/bin); AGGJKR_MPIRUN_OPTIONS: options for
# mpirun (e.g. "--bind-to none"); AGGJKR_TIMER_SYNC=1: LAMMPS's timer sync,
# a barrier before each timed section, so that the time a rank waits for
# the other shows as Sync instead of inside Comm; AGGJKR_DECK_PREFIX:
# LAMMPS commands, one per line, run before the deck (e.g. "neigh_modify
# binsize 2.2084e-7"). Either runs on z slabs, processors 1 1 NP: the
# deck's own switch to them re-reads the input after a clear, which would
# drop the commands given before it.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
usage="usage: run.sh RUNDIR RAGG TAU \"STEP [STEP ...]\" [NP] [STEPS]"
run=$(cd "${1:?$usage}" && pwd)
ragg=${2:?$usage}; tau=${3:?$usage}; steps_at=${4:?$usage}; np=${5:-2}; nsteps=${6:-4000}
bin=${AGGJKR_BIN:-$top/build/bin}
. "$top/tools/launch.sh"; set_launch "$np" ${AGGJKR_MPIRUN_OPTIONS:-}
input=$top/examples/pile-compression/in.pile-compression
prefix=${AGGJKR_DECK_PREFIX:-}
if [ "${AGGJKR_TIMER_SYNC:-0}" = 1 ]; then prefix="timer sync"$'\n'"$prefix"; fi
prefix_vars=()
if [ -n "$prefix" ]; then
  prefixed_deck=$(mktemp); trap 'rm -f "$prefixed_deck"' EXIT
  printf '%s\ninclude %s\n' "$prefix" "$input" > "$prefixed_deck"
  input=$prefixed_deck
  prefix_vars=(-var procs "1 1 $np")
fi
for at in $steps_at; do
  need_restart pile_run "$run" "$at"
  w=$(mktemp -d)
  (cd "$w" && OMP_NUM_THREADS=1 stdbuf -o0 "${launch[@]}" \
    "$bin/lmp" -nocite -log log.lammps -in "$input" "${prefix_vars[@]}" \
    -var restart "$run/pile.restart.$at" -var ragg "$ragg" -var tau "$tau" -var phi_end 0.9 \
    -var every 1000 -var snapshots 100000000 -var steps "$nsteps" -var potentials "$top/potentials" \
    ${AGGJKR_DECK_VARS:-} > screen.txt 2>&1) || { tail -5 "$w/screen.txt"; exit 1; }
  awk -v np="$np" -v at="$at" '
    /^Loop time of/ {loop = $4; steps = $9; atoms = $12}
    /^(Pair|Neigh|Comm|Output|Modify|Sync|Other) +\|/ {part[$1] = $(NF)}
    /^Neighbor list builds/ {builds = $NF}
    /^Total # of neighbors/ {pairs = $NF}
    END {
      printf "step %s: %d steps of %d atoms on %d ranks: %.4f core-us per atom-step, %.1f ns pair time per neighbour pair, %d neighbour-list builds (every %.0f steps)\n",
        at, steps, atoms, np, loop * np / (steps * atoms) * 1e6,
        loop * part["Pair"] / 100 * np / (steps * pairs) * 1e9, builds, steps / (builds > 0 ? builds : 1)
      printf "  breakdown (%% of loop time): Pair %s, Neigh %s, Comm %s, Modify %s, Output %s,%s Other %s\n",
        part["Pair"], part["Neigh"], part["Comm"], part["Modify"], part["Output"],
        ("Sync" in part ? " Sync " part["Sync"] "," : ""), part["Other"]
    }' "$w/log.lammps"
  echo "  (files in $w)"
done
