# Sourced by the example and benchmark scripts (bash): how to start NP ranks.
#   . "$top/tools/launch.sh"; set_launch NP [MPIRUN_OPTION...]
#   "${launch[@]}" "$bin/lmp" ...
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
