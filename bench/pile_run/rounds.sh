#!/bin/bash
# The real run against the bench, in interleaved rounds: on a host whose
# speed drifts between minutes, one run of each cannot settle a ratio.
# Each round runs, back to back, the pile deck from RUNDIR's data file on
# 1 rank and on 2 (bench/pile_scaling), then the real run resumed from
# pile.restart.STEP on 2 ranks and on 1 (bench/pile_run), and prints the
# four costs and their ratios to that round's 1-rank deck; at the end the
# median and range of each ratio over the rounds.
#   bench/pile_run/rounds.sh RUNDIR RAGG TAU STEP [ROUNDS] [STEPS]
#   e.g. bench/pile_run/rounds.sh examples/pile-compression/out-r12-s1-t2.5e-5 12 2.5e-5 2200000 6 3000
# Also prints the share of this machine's CPU ticks the hypervisor stole
# in each round (/proc/stat): a round with more than 1% stolen timed the
# host (its 2-rank runs slowed 1.5-2.2x), and the medians leave it out.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
usage="usage: rounds.sh RUNDIR RAGG TAU STEP [ROUNDS] [STEPS]"
run=${1:?$usage}; ragg=${2:?$usage}; tau=${3:?$usage}; at=${4:?$usage}
rounds=${5:-6}; nsteps=${6:-3000}
ticks() { awk '/^cpu /{print $2 + $3 + $4, $9}' /proc/stat; }  # busy, stolen
# the two scripts print LAMMPS's last lines on a failure: show them, since
# the cost is read from the output and would come back empty
cost() {  # cost SED_SCRIPT COMMAND...: core-us per atom-step from COMMAND's output
  local pick=$1 out value; shift
  out=$("$@" 2>&1) || { echo "$out" >&2; echo "rounds.sh: failed: $*" >&2; exit 1; }
  value=$(sed -n "$pick" <<<"$out")
  [ -n "$value" ] || { echo "$out" >&2; echo "rounds.sh: no core-us figure in the output of: $*" >&2; exit 1; }
  echo "$value"
}
deck() { cost "s/^ *$1 *[0-9.]* *\([0-9.]*\) .*/\1/p" "$top/bench/pile_scaling/run.sh" --data "$run/pile.data" "$ragg" "$nsteps" "$1"; }
real() { cost 's/.* ranks: \([0-9.]*\) core-us.*/\1/p' "$here/run.sh" "$run" "$ragg" "$tau" "$at" "$1" "$nsteps"; }
table=$(mktemp); trap 'rm -f "$table"' EXIT
for ((k = 1; k <= rounds; k++)); do
  t0=$(ticks)
  d1=$(deck 1x1); d2=$(deck 2x1); r2=$(real 2); r1=$(real 1)
  echo "$k $d1 $d2 $r2 $r1 $t0 $(ticks)" >> "$table"
done
/usr/bin/python3 - "$table" "$at" <<'EOF'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
print(f"core-us per atom-step; the real run from pile.restart.{sys.argv[2]}; ratios to the round's deck on 1 rank")
print("round  deck 1 rank  deck 2 ranks  real 2 ranks  real 1 rank | deck 2r  real 2r  real 1r  real 2r/1r | stolen")
clean = []
for k, d1, d2, r2, r1, b0, s0, b1, s1 in rows:
    d1, d2, r2, r1 = map(float, (d1, d2, r2, r1))
    stolen = (int(s1) - int(s0)) / max(1, int(b1) - int(b0) + int(s1) - int(s0))
    q = (d2 / d1, r2 / d1, r1 / d1, r2 / r1)
    if stolen <= 0.01:
        clean.append(q)
    print(f"{k:>5}  {d1:11.4f}  {d2:12.4f}  {r2:12.4f}  {r1:11.4f} | " + "  ".join(f"{x:7.3f}" for x in q) + f" | {100 * stolen:.1f}%")
print(f"over the {len(clean)} of {len(rows)} rounds with at most 1% stolen:")
if not clean:
    print("  none: the host was busy; run again later")
for name, col in zip(("deck 2 ranks", "real 2 ranks", "real 1 rank", "real 2r / 1r"), zip(*clean)):
    print(f"  {name}: median {statistics.median(col):.3f}, range {min(col):.3f}-{max(col):.3f}")
EOF
