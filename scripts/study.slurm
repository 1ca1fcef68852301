#!/usr/bin/env bash
# A study on a Slurm cluster (docs/DISTRIBUTED.md, "A study across machines"): one job-array task per line
# of a study file, the same file scripts/study.sh runs with GNU parallel. From the repository's root:
#   sbatch --array=1-$(scripts/study.sh count FILE) scripts/study.slurm FILE
# Each task runs its line in the folder sbatch was called from (the binary, the data and runs/ on a shared
# file system). A task killed by its time limit resumes from its checkpoint when resubmitted:
#   sbatch --array=K scripts/study.slurm FILE
# STUDY_DRY_RUN=1 prints the task's line instead of running it.
#SBATCH --job-name=modescope-study
#SBATCH --cpus-per-task=1
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
file=${1:?usage: sbatch --array=1-N scripts/study.slurm STUDY_FILE}
task=${SLURM_ARRAY_TASK_ID:?not a job-array task (sbatch --array=1-N)}
[ -f "$file" ] || { echo "study.slurm: $file: no such study file" >&2; exit 2; }
line=$(grep -v '^[[:space:]]*#' "$file" | grep -v '^[[:space:]]*$' | sed -n "${task}p")
[ -n "$line" ] || { echo "study.slurm: $file has no line $task" >&2; exit 2; }
if [ -n "${STUDY_DRY_RUN:-}" ]; then printf '%s\n' "$line"; exit 0; fi
export OPENBLAS_NUM_THREADS=1
exec bash -c "$line"
