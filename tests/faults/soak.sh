#!/bin/bash
# The soak: in.soak on a small pile (8 aggregates of 10 r, 4000 grains) for
# STEPS steps on 1 rank, then: no NaN, the energy balance's drift against
# the work the top wall did, LAMMPS's memory estimate and the process's
# resident memory at the first and the last restart interval.
#   tests/faults/soak.sh STEPS [WORKDIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
steps=${1:?usage: soak.sh STEPS [WORKDIR]}
work=${2:-$(mktemp -d)}
bin=${AGGJKR_BIN:-$top/build/bin}
mkdir -p "$work" && cd "$work"
"$bin/aggjkr-build" pile --n-agg 8 --r-agg 10 --box 5 --seed 2 --out pile.data > /dev/null
OMP_NUM_THREADS=1 "$bin/lmp" -nocite -in "$here/in.soak" -var data pile.data \
  -var potentials "$top/potentials" -var steps "$steps" -log log.lammps > screen.txt 2>&1 &
pid=$!
# resident memory, every 20 s
: > rss.txt
while kill -0 $pid 2>/dev/null; do
  awk '/VmRSS/ {print $2}' /proc/$pid/status 2>/dev/null >> rss.txt || true
  sleep 20
done
wait $pid
/usr/bin/python3 - <<'PY'
import numpy as np, re
rows = np.loadtxt("soak.txt")
step, bal, work, ke, pe, phi, nan = rows.T
print(f"{int(step[-1])} steps, {len(rows)} checks, phi {phi[0]:.4f} -> {phi[-1]:.4f}")
print(f"NaN at any check: {int(nan.sum())}")
drift = bal - bal[0]
print(f"energy balance: largest drift {np.abs(drift).max():.3e} J, "
      f"{np.abs(drift).max() / max(abs(work[-1]), 1e-300):.2e} of the top wall's work {work[-1]:.3e} J")
log = open("log.lammps").read()
mem = [float(m) for m in re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = [\d.]+ \| ([\d.]+)", log)]
print(f"LAMMPS's memory estimate: {mem[0]:.3f} -> {mem[-1]:.3f} MB per rank" if mem else "no memory line")
rss = np.atleast_1d(np.loadtxt("rss.txt")) / 1024.0
rss = rss[1:] if len(rss) > 2 else rss    # the first sample: before LAMMPS has started
n = max(len(rss) // 10, 1)
print(f"resident memory: first tenth {rss[:n].mean():.1f} MB, last tenth {rss[-n:].mean():.1f} MB, "
      f"max {rss.max():.1f} MB ({len(rss)} samples)")
PY
