#!/bin/bash
# One pile at the paper's aspect (N_agg = 200/144 box^2: 50 aggregates in a
# box 6 r_agg wide), built and squeezed by in.pile-compression, resumable.
#   examples/pile-compression/run.sh R_AGG SEED TAU [NP] [PHI_END]
#   (defaults NP 2, PHI_END 0.66)
# Writes into examples/pile-compression/out-rR-sS-tTAU/ (AGGJKR_OUT sets
# another directory). Run it again after an interrupted or time-limited job
# (AGGJKR_DECK_VARS="-var walltime HH:MM:SS"): it carries on from the newest
# pile.restart.STEP there and appends to the deck's files. Extra deck
# variables go in AGGJKR_DECK_VARS; AGGJKR_BOX sets the box side (default 6),
# AGGJKR_EVERY and AGGJKR_SNAPSHOTS the deck's output and restart intervals
# (default 2000 and 100000 steps). A job killed at any point resumes from
# the newest restart file LAMMPS can read, with the outputs cut back to it.
# Needs the build (./setup.sh build).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
ragg=${1:?usage: run.sh R_AGG SEED TAU [NP] [PHI_END]}
seed=${2:?usage: run.sh R_AGG SEED TAU [NP] [PHI_END]}
tau=${3:?usage: run.sh R_AGG SEED TAU [NP] [PHI_END]}
np=${4:-2}
phi_end=${5:-0.66}
box=${AGGJKR_BOX:-6}
bin=${AGGJKR_BIN:-$top/build/bin}
out=${AGGJKR_OUT:-$here/out-r$ragg-s$seed-t$tau}
mkdir -p "$out" && cd "$out"
if [ -e done ]; then
  echo "$out: finished already (remove $out/done to run again)"; exit 0
fi
# after a job killed at any point: the newest restart file LAMMPS can read
# whole, and the outputs cut back to its step (tools/resume.sh)
. "$top/tools/resume.sh"
join_outputs .
newest=$(newest_readable_restart . "$bin/lmp")
if [ -n "$newest" ] && [ -s compression.txt ]; then
  start=(-var restart "$newest" $(resume_outputs . "$bin/lmp" "${newest##*.}"))
  log="log.${newest##*.}.lammps"
  echo "resuming from $out/$newest"
else
  "$bin/aggjkr-build" pile --n-agg paper --box "$box" --r-agg "$ragg" --seed "$seed" \
    --out pile.data | tee build.txt
  start=(-var data pile.data)
  log=log.lammps
fi
. "$top/tools/launch.sh"; set_launch "$np"
SECONDS=0
OMP_NUM_THREADS=1 stdbuf -o0 "${launch[@]}" "$bin/lmp" -in "$here/in.pile-compression" \
  "${start[@]}" -var ragg "$ragg" -var tau "$tau" -var phi_end "$phi_end" \
  -var every "${AGGJKR_EVERY:-2000}" -var snapshots "${AGGJKR_SNAPSHOTS:-100000}" \
  -var potentials "$top/potentials" \
  ${AGGJKR_DECK_VARS:-} -log "$log" > screen.txt 2>&1 || true
join_outputs .
echo "$log: $SECONDS s wall time on $np ranks" >> walltime.txt
grep -q "Total wall time" "$log" || { tail -5 "$log"; echo "LAMMPS failed, see $out/$log"; exit 1; }
if grep -q "Fix halt condition for fix-id stop met" "$log"; then
  touch done; echo "$out: reached phi_end = $phi_end"
else
  echo "$out: not finished; run this script again to carry on"
fi
