#!/usr/bin/env bash
# tools/slurm/falsify-shard.sbatch: one shard of one iteration of a mend falsify search, run as
# one task of a Slurm job array (tools/slurm/falsify.sh submits one array per iteration).
#
#   MEND=build/tools/mend OUT=runs/f sbatch --array=0-7 tools/slurm/falsify-shard.sbatch
#
# Task I of an array of N tasks runs `mend falsify --out $OUT --shard I/N`: the trials k with
# k % N == I of the first iteration $OUT/falsify.jsonl lacks, into
# $OUT/shards/ITERATION/I-of-N.jsonl. The search's settings come from $OUT (falsify.json,
# config.toml), which the coordinator (`mend falsify ... --shards N`) wrote. The array must be
# 0-<N-1> with every index (a throttle such as 0-7%2 is fine).
#
# Settings come from the environment (sbatch hands the caller's environment to the job):
#   MEND    the mend binary (required)
#   OUT     the search's directory (required)
#   JOBS    --jobs J, worker threads (default: $SLURM_CPUS_PER_TASK, else 1)
# Relative paths start at the directory sbatch was called in (the job's working directory).
#SBATCH --job-name=mend-falsify
#SBATCH --output=%x-%A_%a.out
set -euo pipefail

die() { echo "falsify-shard.sbatch: error: $*" >&2; exit 2; }
need() { [ -n "${!1:-}" ] || die "$1 is not set (e.g. $2); see the top of tools/slurm/falsify-shard.sbatch"; }
is_count() { [[ $1 =~ ^[0-9]+$ ]] && [ "$1" -gt 0 ]; }

need MEND MEND=build/tools/mend
need OUT OUT=runs/f
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] && [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ] \
  || die "not a job-array task: submit with sbatch --array=0-<N-1> (or tools/slurm/falsify.sh)"
task=$SLURM_ARRAY_TASK_ID
count=$SLURM_ARRAY_TASK_COUNT
[ "${SLURM_ARRAY_TASK_MIN:-0}" = 0 ] && [ "${SLURM_ARRAY_TASK_MAX:-$((count - 1))}" = $((count - 1)) ] \
  || die "the array must be 0-$((count - 1)) with every index, not" \
         "${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} with $count tasks"
command -v -- "$MEND" >/dev/null || die "MEND=$MEND is not an executable (working directory $PWD)"
[ -f "$OUT/falsify.json" ] || die "OUT=$OUT holds no search (no falsify.json; working directory $PWD)"
jobs=${JOBS:-${SLURM_CPUS_PER_TASK:-1}}
is_count "$jobs" || die "JOBS=$jobs is not a positive integer"

args=(falsify --out "$OUT" --shard "$task/$count" --jobs "$jobs")
echo "falsify-shard.sbatch: job ${SLURM_ARRAY_JOB_ID:-?}_$task on $(hostname), $(date -u +%FT%TZ):" \
     "$MEND ${args[*]}"
exec "$MEND" "${args[@]}"
