# Sourced by the scripts that resume a pile run (bash): where to resume
# from after a job was killed, and the outputs cut back to that point.
#   . "$top/tools/resume.sh"
#   join_outputs RUNDIR                             # first, always
#   restart=$(newest_readable_restart RUNDIR LMP)   # "" if there is none
#   vars=$(resume_outputs RUNDIR LMP STEP)          # deck variables to add
#   ... run the deck with -var restart $restart $vars ...
#   join_outputs RUNDIR
# A job killed between two restart writes (walltime, OOM, scancel, a lost
# node) has written rows past its last restart file, which the resumed run
# writes again; one killed during write_restart leaves a truncated file
# that read_restart refuses (newest_readable_restart sets it aside).
# A LAMMPS whose fix ave/time cannot append (29Sep2021) writes a resumed
# run's rows into fresh files: the rows before wait in FILE.before, and
# join_outputs puts them back in front, also after a job killed meanwhile.

AVE_TIME_FILES="compression.txt totals.txt angles.txt section.txt"

# Does this LAMMPS's fix ave/time take the keyword 'append'?
ave_time_appends() {
  printf 'region b block 0 1 0 1 0 1\ncreate_box 1 b\nvariable a equal 1\nfix f all ave/time 1 1 1 v_a append /dev/null\n' |
    OMP_NUM_THREADS=1 ${RESUME_LAUNCH:-} "$1" -nocite -log none -screen none > /dev/null 2>&1
}

# FILE.before (the rows before a resume on a LAMMPS that cannot append)
# back in front of FILE's rows; nothing to do when FILE already starts
# with them (a job killed after joining, before removing FILE.before)
join_outputs() {
  local run=$1 f before
  for f in $AVE_TIME_FILES; do
    before="$run/$f.before"
    [ -f "$before" ] || continue
    if [ -f "$run/$f" ] && [ "$(grep -v -m1 '^#' "$run/$f")" != "$(grep -v -m1 '^#' "$before")" ]; then
      { cat "$before"; grep -v '^#' "$run/$f" || true; } > "$run/.$f.join"
      mv "$run/.$f.join" "$run/$f"
      rm "$before"
    elif [ ! -f "$run/$f" ]; then
      mv "$before" "$run/$f"    # one step: a kill leaves one file or the other
    else
      rm "$before"
    fi
  done
}

# Before a resume from the restart file of STEP: the outputs cut back to
# it (trim_outputs), and on a LAMMPS that cannot append, set aside for
# join_outputs; prints the deck variables that go with it ("-var fmode
# file", or nothing)
resume_outputs() {
  local run=$1 lmp=$2 step=$3 f
  trim_outputs "$run" "$step"
  ave_time_appends "$lmp" && return 0
  for f in $AVE_TIME_FILES; do
    [ -f "$run/$f" ] && mv "$run/$f" "$run/$f.before"
  done
  echo "-var fmode file"
}

# The newest pile.restart.STEP in RUNDIR that LAMMPS reads to its end; a
# newer one cut short (LAMMPS: "Incomplete or corrupted", "Unexpected end
# of file", "byte ordering is not recognized" for one cut within its first
# 20 bytes, "Invalid LAMMPS restart file" for an empty one) is renamed
# FILE.incomplete, with a message. Any other failure to read one (a LAMMPS
# of another restart format, a missing style, a crash) stops with
# LAMMPS's error and renames nothing. RESUME_LAUNCH: what starts one
# LAMMPS process here, put before LMP and split at spaces (e.g. "srun -n
# 1" for an MPI stack that runs it only so; no quoted words).
RESTART_CUT_SHORT='Incomplete or corrupted LAMMPS restart file|Unexpected end of file|byte ordering is not recognized|Invalid LAMMPS restart file'
newest_readable_restart() {
  local run=$1 lmp=$2 f out rc files
  files=$(ls "$run" | grep -E '^pile\.restart\.[0-9]+$' | sort -t. -k3 -nr || true)
  [ -n "$files" ] || return 0
  # a LAMMPS that cannot start here would make every file look unreadable
  # (stdbuf: an aborting MPI LAMMPS loses its buffered message otherwise)
  if ! OMP_NUM_THREADS=1 ${RESUME_LAUNCH:-} stdbuf -o0 "$lmp" -h > /dev/null 2>&1; then
    echo "resume: '${RESUME_LAUNCH:+$RESUME_LAUNCH }stdbuf -o0 $lmp' does not start here (a wrong" \
      "path, no stdbuf, or an MPI stack that runs LAMMPS only under srun or mpirun: set" \
      "RESUME_LAUNCH, e.g. RESUME_LAUNCH=\"srun -n 1\"), so the restart files cannot be checked" >&2
    return 1
  fi
  for f in $files; do
    # the one command on standard input: no file to leave behind
    rc=0
    out=$(OMP_NUM_THREADS=1 ${RESUME_LAUNCH:-} stdbuf -o0 "$lmp" -nocite -log none \
      -var f "$run/$f" <<< 'read_restart ${f}' 2>&1) || rc=$?
    if [ $rc -eq 0 ]; then
      echo "$f"
      return 0
    fi
    if ! grep -qE "$RESTART_CUT_SHORT" <<< "$out"; then
      echo "resume: $run/$f cannot be read, and not because it was cut short (exit status $rc;" \
        "renamed nothing): $(grep -m1 ERROR <<< "$out" || tail -3 <<< "$out")" >&2
      return 1
    fi
    echo "resume: $run/$f cannot be read to its end (a job killed while writing it):" \
      "renamed $f.incomplete, trying the previous one" >&2
    mv "$run/$f" "$run/$f.incomplete"
  done
  return 0
}

# Cut the deck's appended outputs in RUNDIR back to the rows at or before
# STEP (and drop a last row or block cut short by the kill): ave/time files
# with one row per step (compression.txt, totals.txt) or a block per step
# (angles.txt, section.txt), and dump local blocks (contacts.dump).
trim_outputs() {
  local run=$1 step=$2 f tmp
  for f in compression.txt totals.txt; do
    [ -f "$run/$f" ] || continue
    tmp="$run/.$f.trim"
    awk -v s="$step" '/^#/ {print; next}
      { if (nf == 0) nf = NF; if (NF == nf && $1 + 0 <= s) print }' "$run/$f" > "$tmp"
    mv "$tmp" "$run/$f"
  done
  for f in angles.txt section.txt; do
    [ -f "$run/$f" ] || continue
    tmp="$run/.$f.trim"
    awk -v s="$step" '
      function flush() { if (n > 0 && got == want && bstep + 0 <= s) printf "%s", block; block = ""; n = 0 }
      /^#/ {print; next}
      NF == 2 && got == want { flush(); bstep = $1; want = $2; got = 0; block = $0 "\n"; n = 1; next }
      { block = block $0 "\n"; got++ }
      END { flush() }' "$run/$f" > "$tmp"
    mv "$tmp" "$run/$f"
  done
  for f in contacts.dump; do
    [ -f "$run/$f" ] || continue
    tmp="$run/.$f.trim"
    awk -v s="$step" '
      function flush() { if (n > 0 && rows == want && bstep + 0 <= s) printf "%s", block; block = ""; n = 0 }
      /^ITEM: TIMESTEP/ { flush(); block = $0 "\n"; n = 1; getline; bstep = $1; block = block $0 "\n";
                          want = -1; rows = 0; inrows = 0; next }
      /^ITEM: NUMBER OF ENTRIES/ { block = block $0 "\n"; getline; want = $1; block = block $0 "\n"; next }
      /^ITEM: ENTRIES/ { block = block $0 "\n"; inrows = 1; next }
      { block = block $0 "\n"; if (inrows) rows++ }
      END { flush() }' "$run/$f" > "$tmp"
    mv "$tmp" "$run/$f"
  done
}
