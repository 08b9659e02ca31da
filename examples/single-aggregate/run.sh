#!/bin/bash
# Single-aggregate compression (paper section 4): build a CPE aggregate,
# squeeze it between the JKR walls, fit the force law, plot.
#   examples/single-aggregate/run.sh [R_AGG] [SEED] [NP] [TAU] [TANGENTIAL]
#   (defaults 16 1 2 1e-4 none)
# TAU = 1e-4 s is the paper's. TANGENTIAL: none (frictionless, the paper's)
# or wada (sliding, rolling and twisting friction). Extra deck variables go
# in AGGJKR_DECK_VARS (e.g. "-var dmax 20 -var walltime 11:50:00").
# Writes into examples/single-aggregate/out-rR-sS-tTAU/ (out-rR-sS-tTAU-wada/
# with friction). Run again after an
# interrupted or time-limited job: it carries on from the newest
# aggregate.restart.STEP there (log.STEP.lammps) and appends to force.csv.
# Needs the build (./setup.sh build).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
ragg=${1:-16}
seed=${2:-1}
np=${3:-2}
tau=${4:-1e-4}
tangential=${5:-none}
case $tangential in
  none) suffix="" ;;
  wada) suffix="-wada" ;;
  *) echo "run.sh: TANGENTIAL must be none or wada, not $tangential" >&2; exit 1 ;;
esac
bin=${AGGJKR_BIN:-$top/build/bin}
out=${AGGJKR_OUT:-$here/out-r$ragg-s$seed-t$tau$suffix}
mkdir -p "$out" && cd "$out"
if [ -e done ]; then
  echo "$out: finished already (remove $out/done to run again)"; exit 0
fi
newest=$(ls aggregate.restart.* 2>/dev/null | sort -t. -k3 -n | tail -1 || true)
if [ -n "$newest" ] && [ -s force.csv ]; then
  start=(-var restart "$newest")
  # a job killed after its last restart file wrote rows past it: drop them
  awk -F, -v s="${newest##*.}" 'NR == 1 || /^#/ || $1 <= s' force.csv > force.csv.tmp
  mv force.csv.tmp force.csv
  log="log.${newest##*.}.lammps"
  echo "resuming from $out/$newest"
else
  "$bin/aggjkr-build" cpe --r-agg "$ragg" --seed "$seed" --out "cpe$ragg.data"
  start=(-var data "cpe$ragg.data")
  log=log.lammps
fi
. "$top/tools/launch.sh"; set_launch "$np"
OMP_NUM_THREADS=1 stdbuf -o0 "${launch[@]}" "$bin/lmp" -in "$here/in.single-aggregate" \
  "${start[@]}" -var ragg "$ragg" -var tau "$tau" -var tangential "$tangential" \
  -var potentials "$top/potentials" \
  ${AGGJKR_DECK_VARS:-} -log "$log" | grep -E "^ +[0-9]+ |Loop time|ERROR|WARNING" || true
grep -q "Total wall time" "$log" || { echo "LAMMPS failed, see $out/$log"; exit 1; }
if ! grep -q "^finished: delta_wall" "$log"; then
  grep "^stopped at step" "$log" || true
  echo "$out: not finished; run this script again to carry on"; exit 0
fi
touch done
PYTHONPATH="$(dirname "$bin")/python" /usr/bin/python3 -m aggjkr plot-single force.csv --r-agg "$ragg" \
  --out force.png
echo "results in $out: force.csv, force.png, log*.lammps"
