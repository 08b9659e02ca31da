#!/bin/bash
# The paper's section-4 set at its tau = 1e-4 s: five seeds at r_agg = 32 r
# (to delta_wall = 2 um), five at 16 r (to 1.5 um) and one at 64 r (to
# 4 um); and on request five at 12 r (to 1.1 um: 12:1 ... 12:5, the force
# law of the 12 r pile) and three at 20 r (to 1.8 um: 20:1 ... 20:3, that
# of the 20 r pile), each on one core, JOBS at a time (default 2). Each run resumes
# from its restart files when this script is started again, and a
# finished run is skipped, so the set can be spread over batch jobs or
# working sessions. Then: python3 -m aggjkr section4 (see README.md).
#   examples/single-aggregate/section4.sh [JOB ...]   JOB = R_AGG:SEED, default all
set -euo pipefail
trap "kill 0" INT TERM    # stopping the script stops its runs
here=$(cd "$(dirname "$0")" && pwd)
jobs=("$@")
[ ${#jobs[@]} -gt 0 ] || jobs=(32:1 32:2 32:3 16:1 16:2 16:3 16:4 16:5 32:4 32:5 64:1)
for j in "${jobs[@]}"; do
  case ${j%%:*} in
    12) vars="-var dmax 11 -var every 1000" ;;
    16) vars="-var dmax 15 -var every 1000" ;;
    20) vars="-var dmax 18 -var every 1000" ;;
    32) vars="-var dmax 20 -var every 2500" ;;
    64) vars="-var dmax 40 -var every 5000" ;;
    *) echo "section4.sh: r_agg must be 12, 16, 20, 32 or 64, not ${j%%:*}" >&2; exit 1 ;;
  esac
  echo "${j%%:*} ${j##*:} $vars"
done | xargs -P "${JOBS:-2}" -L 1 sh -c \
  'r=$1 s=$2; shift 2; AGGJKR_DECK_VARS="$*" "$0/run.sh" $r $s 1 1e-4 > "$0/section4-r$r-s$s.out" 2>&1' "$here"
