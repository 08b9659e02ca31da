#!/bin/bash
# Kill and resume: a small pile run (examples/pile-compression/run.sh) killed
# with SIGKILL at random moments, write_restart included, and resumed each
# time with run.sh, until it reaches phi_end. Then:
#  - no step is missing or repeated in compression.txt, totals.txt,
#    angles.txt, section.txt and contacts.dump;
#  - the run reached phi_end;
#  - its last resume equals a run from the same restart file never killed
#    (and, printed, how far the killed run follows the run never killed);
#  - every restart file cut short was found and set aside.
#   tests/faults/kill-resume.sh KILLS [NP] [WORKDIR] [TAU]
# Prints the counts and exits 1 on a failure. CI runs it with a few kills;
# the figures of the note come from KILLS = 50.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
kills=${1:?usage: kill-resume.sh KILLS [NP] [WORKDIR] [TAU]}
np=${2:-1}
work=${3:-$(mktemp -d)}
tau=${4:-2e-7}
mkdir -p "$work"
rm -rf "$work/whole" "$work/killed" "$work/again" "$work"/*.out
# 50 aggregates of 7 r (8600 grains), squeezed fast to phi 0.2 (TAU: default
# 2e-7 s, 9000 steps; 1e-6 s, 44,000 steps, for 50 kills), a restart
# file every 600 steps
export AGGJKR_EVERY=100 AGGJKR_SNAPSHOTS=600
run() { AGGJKR_OUT="$1" "$top/examples/pile-compression/run.sh" 7 1 "$tau" "$np" 0.2 >> "$1.out" 2>&1; }
export -f run
export top np tau

# the reference: never killed
run "$work/whole" || { cat "$work/whole.out"; exit 1; }
[ -e "$work/whole/done" ] || { echo "the reference run did not finish"; exit 1; }

killed=0 truncated=0 resumes=0 rc=0
RANDOM=4711
while [ ! -e "$work/killed/done" ]; do
  # its own process group: run.sh, mpirun and the ranks die together
  setsid bash -c 'run "$0"' "$work/killed" &
  pid=$!
  if [ $killed -lt "$kills" ]; then
    # 0.3 to 5 s in: starting, reading a restart file, stepping or
    # writing one (a segment passes a restart file after about 2 s)
    sleep "$(awk -v r=$RANDOM 'BEGIN {printf "%.2f", 0.3 + 4.7 * r / 32767}')"
    if kill -0 $pid 2>/dev/null; then
      kill -9 -- -$pid 2>/dev/null || true
      killed=$((killed + 1))
      # every fifth kill lands in write_restart: its file cut short (a
      # write of 8600 grains is too quick to be hit by chance)
      newest=$(ls "$work/killed" | grep -E '^pile\.restart\.[0-9]+$' | sort -t. -k3 -n | tail -1 || true)
      if [ $((killed % 5)) -eq 0 ] && [ -n "$newest" ]; then
        size=$(stat -c %s "$work/killed/$newest")
        truncate -s $((size * (RANDOM % 90 + 5) / 100)) "$work/killed/$newest"
        truncated=$((truncated + 1))
      fi
    fi
  fi
  wait $pid 2>/dev/null || true
  resumes=$((resumes + 1))
  [ $resumes -gt $((kills + 20)) ] && { echo "no progress after $resumes starts"; exit 1; }
done
# each start reports an unreadable restart file it set aside
incomplete=$(grep -c "cannot be read to its end" "$work/killed.out" || true)

# steps of each output, in order: none repeated, none missing
steps() {   # file kind -> one step per line
  case $2 in
    rows) awk '!/^#/ {print $1}' "$1" ;;
    blocks) awk '/^#/ {next} NF == 2 && got == want {want = $2; got = 0; print $1; next} {got++}' "$1" ;;
    dump) awk '/^ITEM: TIMESTEP/ {getline; print $1}' "$1" ;;
  esac
}
for spec in compression.txt:rows totals.txt:rows angles.txt:blocks section.txt:blocks \
            contacts.dump:dump; do
  f=${spec%%:*} kind=${spec##*:}
  a=$(steps "$work/whole/$f" $kind | md5sum) b=$(steps "$work/killed/$f" $kind | md5sum)
  rep=$(steps "$work/killed/$f" $kind | sort -n | uniq -d | wc -l)
  n=$(steps "$work/killed/$f" $kind | wc -l)
  if [ "$a" != "$b" ] || [ "$rep" -ne 0 ]; then
    echo "FAILED: $f: $rep repeated steps, the steps differ from the run never killed"; rc=1
  else
    echo "$f: $n steps, as the run never killed, none repeated"
  fi
done
# a resume from a given restart file equals a run from that file never
# killed: the killed run's last resume against a fresh copy of its start
# (run.sh notes each segment that ended by itself in walltime.txt: the last
# one is the segment never killed, log.STEP.lammps when it resumed)
last=$(tail -1 "$work/killed/walltime.txt" | sed -n 's/^log\.\([0-9]*\)\.lammps:.*/\1/p')
if [ -n "$last" ]; then
  mkdir -p "$work/again"
  cp "$work/killed/pile.restart.$last" "$work/killed/build.txt" "$work/again/"
  for f in compression.txt totals.txt angles.txt section.txt contacts.dump; do
    cp "$work/killed/$f" "$work/again/"
  done
  . "$top/tools/resume.sh"; trim_outputs "$work/again" "$last"
  run "$work/again" || { cat "$work/again.out"; exit 1; }
  /usr/bin/python3 - "$work/again/compression.txt" "$work/killed/compression.txt" "$last" <<'PY' || rc=1
import sys, numpy as np
a, b = (np.loadtxt(f) for f in sys.argv[1:3])
s = float(sys.argv[3])
a, b = a[a[:, 0] > s], b[b[:, 0] > s]
d = (np.abs(a - b) / (np.abs(a).max(axis=0) + 1e-300)).max() if a.shape == b.shape else np.inf
print(f"resumed from step {s:.0f} after the last kill, against a run from that file never "
      f"killed: {len(a)} rows, largest relative difference {d:.2e}")
sys.exit(0 if d < 1e-12 else 1)
PY
else
  echo "the last segment started afresh (no readable restart file was left)"
fi
# against the run never killed, for the record: each resume continues its
# step to round-off (tests/python/test_resume.py: 2e-13 over 400 steps),
# but this fast squeeze of 8600 grains amplifies round-off (contacts that
# break a step earlier or later) until whole runs part, as two uninterrupted
# runs on different rank counts do; the exact check is the one above
/usr/bin/python3 - "$work/whole/compression.txt" "$work/killed/compression.txt" <<'PY'
import sys, numpy as np
a, b = (np.loadtxt(f) for f in sys.argv[1:3])
d = np.abs(a - b) / (np.abs(a).max(axis=0) + 1e-300)
first = np.argmax(d.max(axis=1) > 1e-5) if (d.max(axis=1) > 1e-5).any() else len(d)
print(f"against the run never killed: the same to compression.txt's 6 digits up to step "
      f"{a[first - 1, 0]:.0f} of {a[-1, 0]:.0f}, then parting by round-off growth "
      f"(largest difference {d.max():.2e} of a column's largest value)")
PY
echo "kills: $killed ($truncated in write_restart), starts: $resumes, restart files found incomplete and set aside: $incomplete"
[ "$incomplete" -ge "$truncated" ] || { echo "FAILED: $truncated restart files cut short, $incomplete set aside"; rc=1; }
exit $rc
