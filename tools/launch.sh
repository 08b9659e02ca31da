# Sourced by the example and benchmark scripts (bash): how to start NP ranks,
# and the restart file of a pile run to start from.
#   . "$top/tools/launch.sh"; set_launch NP [MPIRUN_OPTION...]
#   "${launch[@]}" "$bin/lmp" ...
#   need_restart SCRIPT RUNDIR STEP   (exits with the steps RUNDIR has)
# One rank runs lmp itself, without mpirun: Open MPI binds a lone rank to
# core 0, so two 1-rank jobs started side by side would share that core at
# half speed each. More ranks go through mpirun (AGGJKR_MPIRUN names
# another), oversubscribed so that a balance study may use more ranks than
# cores, and allowed as root where the scripts run as root (containers, CI).
set_launch() {
  local np=$1; shift
  launch=()
  if [ "$np" -gt 1 ]; then
    launch=("${AGGJKR_MPIRUN:-mpirun}" -np "$np" --oversubscribe "$@")
    if [ "$(id -u)" -eq 0 ]; then launch+=(--allow-run-as-root); fi
  fi
}

# before LAMMPS aborts on a missing file (its message lost in mpirun's
# output), name the restart steps the run does have
need_restart() {
  local script=$1 run=$2 step=$3
  if [ ! -f "$run/pile.restart.$step" ]; then
    echo "$script: no $run/pile.restart.$step; the run's restart files are at steps:" \
      $(ls "$run" | sed -n 's/^pile\.restart\.//p' | sort -n) >&2
    exit 1
  fi
}
