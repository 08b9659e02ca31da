#!/bin/bash
# Compress a hierarchical pile across batch-queue limits: each job runs the
# deck until 10 minutes before its time limit, writes pile.restart.STEP and
# resubmits itself, until the pile reaches phi_end. Submit once from the
# run directory:   sbatch --export=ALL,RESUME_TOOLS=/path/to/USER-AGGJKR/tools pile.slurm
#SBATCH --job-name=pile32
#SBATCH --ntasks=256
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
#SBATCH --output=slurm-%j.out
set -euo pipefail
LMP=${LMP:-lmp}
DECK=${DECK:-in.pile-compression}
VARS=${VARS:-"-var data pile32.data -var ragg 32 -var tau 2e-4 -var phi_end 0.6"}
WALLTIME=${WALLTIME:-23:50:00}       # the run stops itself here, leaving time to write

# a job killed at any point (time limit, OOM, scancel, a lost node): the
# newest restart file LAMMPS reads whole, the outputs cut back to its step.
# RESUME_TOOLS: the project's tools/ folder (resume.sh); RESUME_LAUNCH="srun
# -n 1" where LAMMPS starts only under srun (the check reads each file)
. "${RESUME_TOOLS:?set RESUME_TOOLS to the USER-AGGJKR tools/ folder}/resume.sh"
join_outputs .
newest=$(newest_readable_restart . "$LMP")
resume=""
if [ -n "$newest" ]; then resume="-var restart $newest $(resume_outputs . "$LMP" "${newest##*.}")"; fi
rc=0
srun "$LMP" -in "$DECK" $VARS $resume -var walltime "$WALLTIME" -log "log.lammps.$SLURM_JOB_ID" || rc=$?
join_outputs .
[ $rc -eq 0 ] || { echo "LAMMPS stopped with status $rc: see log.lammps.$SLURM_JOB_ID"; exit $rc; }

# the deck prints this line when fix halt stopped it at phi_end
if grep -q "Fix halt condition for fix-id stop met" "log.lammps.$SLURM_JOB_ID"; then
  echo "phi_end reached"
else
  sbatch "$0"
fi
