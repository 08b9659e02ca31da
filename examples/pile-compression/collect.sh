#!/bin/bash
# The compact outputs of a pile run, as results-aspect/ commits them: the
# deck's files (compression.txt, totals.txt, angles.txt, section.txt,
# contacts.dump), forces.txt and the aggforces dumps of aggregate-forces.sh,
# build.txt and walltime.txt of run.sh, the LAMMPS logs, and the snapshots
# of the steps given (default: the first and the last). Snapshots, aggforces
# dumps and logs are gzipped, any other file over 100 KB too (PileRun reads
# NAME.gz where NAME is absent). Restart files and pile.data are left out.
#   examples/pile-compression/collect.sh RUNDIR DEST [SNAPSHOT_STEP...]
set -euo pipefail
src=$(cd "${1:?usage: collect.sh RUNDIR DEST [SNAPSHOT_STEP...]}" && pwd)
dest=${2:?usage: collect.sh RUNDIR DEST [SNAPSHOT_STEP...]}
shift 2
[ -s "$src/compression.txt" ] || { echo "collect.sh: no compression.txt in $src" >&2; exit 1; }
if [ -e "$dest" ] && [ ! -d "$dest" ]; then
  echo "collect.sh: $dest is not a directory" >&2; exit 1
elif [ -d "$dest" ] && [ -n "$(ls -A "$dest")" ]; then
  echo "collect.sh: $dest exists and is not empty; remove it first" >&2; exit 1
fi
steps=("$@")
if [ ${#steps[@]} -eq 0 ]; then
  all=$(ls "$src" | sed -n 's/^snapshot\.\([0-9]*\)\.dump$/\1/p' | sort -n)
  [ -n "$all" ] && steps=($(echo "$all" | head -1) $(echo "$all" | tail -1))
fi
# every snapshot asked for is there before anything is written
for s in "${steps[@]}"; do
  [ -e "$src/snapshot.$s.dump" ] || { echo "collect.sh: no $src/snapshot.$s.dump" >&2; exit 1; }
done
mkdir -p "$dest"
for f in compression.txt totals.txt angles.txt section.txt contacts.dump forces.txt \
         build.txt walltime.txt; do
  [ -e "$src/$f" ] || continue
  if [ "$(stat -c %s "$src/$f")" -gt 100000 ]; then
    gzip -9 -c "$src/$f" > "$dest/$f.gz"
  else
    cp "$src/$f" "$dest/$f"
  fi
done
for f in "$src"/aggforces.*.dump "$src"/log*.lammps; do
  [ -e "$f" ] && gzip -9 -c "$f" > "$dest/$(basename "$f").gz"
done
for s in "${steps[@]}"; do
  gzip -9 -c "$src/snapshot.$s.dump" > "$dest/snapshot.$s.dump.gz"
done
ls -la "$dest"
