#!/usr/bin/env bash
# One shard of a pullsense batch: one task of a Slurm array job, one task per shard, one core.
#
#   sbatch --array=0-$((N - 1)) scripts/slurm/batch.sbatch DIR BATCH-FLAGS...
#
# Array task I runs shard I+1 of N (`--shard slurm`) into DIR/shard-I.jsonl, resuming that file
# if it is there (so a resubmitted task finishes its shard). BATCH-FLAGS are what defines the
# batch (--worlds, --backend, --strategy, --mu-s/--mu-k/--tau0, --seed, --config), the same for
# every task; not --out, --threads, --shard or --resume, which this script sets.
# PULLSENSE_SHARD=K/N overrides the shard (a task resubmitted on its own: see `submit --retry`);
# PULLSENSE names the binary (default: pullsense on PATH). `scripts/slurm/submit` runs this.
#SBATCH --job-name=pullsense-batch
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=pullsense-batch-%A_%a.log
set -euo pipefail
dir=${1:?usage: sbatch --array=0-N-1 batch.sbatch DIR BATCH-FLAGS...}
shift
task=${SLURM_ARRAY_TASK_ID:?this script runs as a Slurm array task (sbatch --array=...)}
mkdir -p "$dir"
rc=0
"${PULLSENSE:-pullsense}" batch "$@" --threads "${SLURM_CPUS_PER_TASK:-1}" \
    --shard "${PULLSENSE_SHARD:-slurm}" --out "$dir/shard-$task.jsonl" --resume || rc=$?
# Exit 1 means some runs ended in error or divergence: they are records in the shard file, so the
# shard is done. (A shard that could not write its runs leaves them missing, and merge says so.)
if [ "$rc" = 1 ]; then
    echo "note: some runs of this shard ended in error or divergence; their records are in $dir/shard-$task.jsonl" >&2
    rc=0
fi
exit "$rc"
