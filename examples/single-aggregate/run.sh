#!/bin/bash
# Single-aggregate compression (paper section 4): build a CPE aggregate,
# squeeze it between the JKR walls, fit the force law, plot.
#   examples/single-aggregate/run.sh [R_AGG] [SEED] [NP]     (defaults 16 1 2)
# Needs the build (./setup.sh build). Writes into examples/single-aggregate/out-rR-sS/.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
ragg=${1:-16}
seed=${2:-1}
np=${3:-2}
bin=${AGGJKR_BIN:-$top/build/bin}
out="$here/out-r$ragg-s$seed"
mkdir -p "$out" && cd "$out"
"$bin/aggjkr-build" cpe --r-agg "$ragg" --seed "$seed" --out "cpe$ragg.data"
launch=()
if [ "$np" -gt 1 ]; then
  launch=(mpirun -np "$np" --oversubscribe)
  [ "$(id -u)" -eq 0 ] && launch+=(--allow-run-as-root)
fi
OMP_NUM_THREADS=1 stdbuf -o0 "${launch[@]}" "$bin/lmp" -in "$here/in.single-aggregate" \
  -var data "cpe$ragg.data" -var ragg "$ragg" -var potentials "$top/potentials" \
  ${AGGJKR_DECK_VARS:-} -log log.lammps | grep -E "^ +[0-9]+ |Loop time|ERROR|WARNING" || true
grep -q "Loop time" log.lammps || { echo "LAMMPS failed, see $out/log.lammps"; exit 1; }
PYTHONPATH="$top/build/python" /usr/bin/python3 -m aggjkr plot-single force.csv --r-agg "$ragg" \
  --out force.png
echo "results in $out: force.csv, force.png, log.lammps"
