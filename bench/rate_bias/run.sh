#!/bin/bash
# Rate bias of a pile run: continue it from one of its restart files at
# another squeeze time scale and compare the two over the same phi range.
#   bench/rate_bias/run.sh RUNDIR STEP RAGG TAU_RUN TAU PHI_END [NP]
# e.g. bench/rate_bias/run.sh run12 2000000 12 2.5e-5 7.5e-5 0.40
# AGGJKR_DECK_VARS: further -var settings of the run, e.g. "-var tangential
# wada" for a frictional run, "-var dt 1e-11" for one made with that dt.
# AGGJKR_BIN: the build to run (default build/bin)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
run=$(cd "${1:?usage: run.sh RUNDIR STEP RAGG TAU_RUN TAU PHI_END [NP]}" && pwd)
step=$2; ragg=$3; tau_run=$4; tau=$5; phi_end=$6; np=${7:-2}
. "$top/tools/launch.sh"; set_launch "$np"
need_restart rate_bias "$run" "$step"
w=$(mktemp -d)
(cd "$w" && OMP_NUM_THREADS=1 stdbuf -o0 "${launch[@]}" "${AGGJKR_BIN:-$top/build/bin}/lmp" \
  -nocite -log log.lammps -in "$here/in.rate_bias" -var restart "$run/pile.restart.$step" \
  -var ragg "$ragg" -var tau_run "$tau_run" -var tau "$tau" -var phi_end "$phi_end" ${AGGJKR_DECK_VARS:-} \
  -var potentials "$top/potentials" > screen.txt 2>&1) || { tail -5 "$w/screen.txt"; exit 1; }
PYTHONPATH="$top/build/python" /usr/bin/python3 "$here/compare.py" "$run/compression.txt" "$w/rate.txt"
echo "(files in $w)"
