#!/bin/bash
# Are two builds' forces bit-identical? Runs in.forces-cmp (a small pile,
# 300 steps of an exp squeeze, frictionless and with tangential wada) with
# each LAMMPS and compares the force/torque dumps and thermo with cmp.
#   tools/forces-cmp/forces-cmp.sh LMP_A LMP_B [NP]
# Prints "identical" or the first difference; exits 1 on a difference.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
a=${1:?usage: forces-cmp.sh LMP_A LMP_B [NP]}
b=${2:?usage: forces-cmp.sh LMP_A LMP_B [NP]}
np=${3:-1}
. "$top/tools/launch.sh"; set_launch "$np"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$top/build/bin/aggjkr-build" pile --n-agg 8 --r-agg 10 --box 5 --seed 2 --out "$work/pile.data" > /dev/null
status=0
for tangential in none wada; do
  for side in a b; do
    lmp=$a; [ $side = b ] && lmp=$b
    OMP_NUM_THREADS=1 "${launch[@]}" "$lmp" -nocite -screen none -log "$work/log.$side" \
      -in "$here/in.forces-cmp" -var data "$work/pile.data" -var potentials "$top/potentials" \
      -var tangential $tangential -var out "$work/f.$side"
    # the thermo rows only: timings and paths differ
    sed -n '/^ *Step /,/^Loop time/p' "$work/log.$side" | grep -v "^Loop time" > "$work/t.$side"
  done
  if cmp "$work/f.a" "$work/f.b" && cmp "$work/t.a" "$work/t.b"; then
    echo "tangential $tangential: identical ($(wc -l < "$work/f.a") dump lines, $(wc -l < "$work/t.a") thermo lines)"
  else
    echo "tangential $tangential: DIFFERENT"; status=1
  fi
done
exit $status
