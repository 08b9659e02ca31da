#!/bin/bash
# The forces between aggregates at every restart file of a pile run
# (in.aggregate-forces), into RUNDIR/forces.txt and RUNDIR/aggforces.STEP.dump,
# for pile-report's F_agg(delta_agg), contact-stress and energy figures.
#   examples/pile-compression/aggregate-forces.sh RUNDIR RAGG TAU [NP]
# Extra variables of the run (e.g. "-var tangential wada") in AGGJKR_DECK_VARS.
# Files measured already (a row in forces.txt) are skipped.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
run=$(cd "${1:?usage: aggregate-forces.sh RUNDIR RAGG TAU [NP]}" && pwd)
ragg=${2:?usage: aggregate-forces.sh RUNDIR RAGG TAU [NP]}
tau=${3:?usage: aggregate-forces.sh RUNDIR RAGG TAU [NP]}
np=${4:-1}
bin=${AGGJKR_BIN:-$top/build/bin}
. "$top/tools/launch.sh"; set_launch "$np"
cd "$run"
files=$(ls pile.restart.* 2>/dev/null | sort -t. -k3 -n || true)
if [ -z "$files" ]; then
  echo "aggregate-forces.sh: no pile.restart.STEP in $run: the forces are measured on the" \
    "restart files of a run of in.pile-compression (examples/pile-compression/run.sh)" >&2
  exit 1
fi
for f in $files; do
  step=${f##*.}
  if [ -e forces.txt ] && awk -v s="$step" '$1 == s {found = 1} END {exit !found}' forces.txt; then
    continue
  fi
  OMP_NUM_THREADS=1 "${launch[@]}" "$bin/lmp" -nocite -log none -screen none \
    -in "$here/in.aggregate-forces" -var restart "$f" -var ragg "$ragg" -var tau "$tau" \
    -var potentials "$top/potentials" ${AGGJKR_DECK_VARS:-} ||
    { echo "aggregate-forces.sh: LAMMPS failed on $run/$f" >&2; exit 1; }
  echo "$run/$f: $(tail -1 forces.txt)"
done
