#!/bin/sh
# Run one LAMMPS regression deck in its own work directory and fail with
# LAMMPS's own message when the deck fails (decks end with 'quit 1' on a
# failed check, LAMMPS exits non-zero on an error).
# usage: run-deck.sh LMP NP DECK WORKDIR [VAR VALUE]...
set -u
lmp=$1; np=$2; deck=$3; work=$4; shift 4
vars=""
while [ $# -ge 2 ]; do vars="$vars -var $1 $2"; shift 2; done
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
export OMP_NUM_THREADS=1
if [ "$np" -gt 1 ]; then
  launch="${AGGJKR_MPIRUN:-mpirun} -np $np --allow-run-as-root --oversubscribe"
else
  launch=""
fi
# unbuffered, so an abort does not swallow the error message
stdbuf -o0 -e0 $launch "$lmp" -nocite -in "$deck" -log log.lammps \
  -var potentials "${AGGJKR_POTENTIALS:-.}" -var decks "$(dirname "$deck")" $vars > screen.txt 2>&1
rc=$?
cat screen.txt
if [ $rc -ne 0 ]; then
  echo "---- deck $deck failed (exit $rc); LAMMPS said:"
  grep -h -E "ERROR|FAILED|WARNING" screen.txt log.lammps 2>/dev/null | sort -u
  exit 1
fi
grep -q "^PASSED" screen.txt || { echo "---- deck $deck printed no PASSED line"; exit 1; }
exit 0
