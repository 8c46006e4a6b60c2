#!/usr/bin/env bash
# tools/slurm/campaign.sbatch: one shard of a mend campaign, run as one task of a Slurm job array.
#
#   MEND=build/tools/mend CONFIG=bench/campaigns/standard.toml OUT=runs/std \
#     sbatch --array=0-7 tools/slurm/campaign.sbatch
#
# Task I of an array of N tasks runs `mend campaign --shard I/N`: the trials with index = I
# (mod N), into $OUT/shard-I (results.jsonl, summary.json, timing.jsonl, config.toml). The array
# must be 0-<N-1> with every index (a throttle such as 0-7%2 is fine). tools/slurm/merge.sbatch
# joins the shards into $OUT; tools/slurm/submit.sh submits both, the merge after the array.
#
# Settings come from the environment (sbatch hands the caller's environment to the job):
#   MEND    the mend binary (required)
#   CONFIG  the campaign's TOML file (required)
#   OUT     the campaign's output directory (required)
#   TRIALS  --trials N (default: the config's)
#   SEED    --seed S (default: the config's)
#   POLICY  --policy P,P,... (default: the config's)
#   JOBS    --jobs J, worker threads (default: $SLURM_CPUS_PER_TASK, else 1)
# Relative paths start at the directory sbatch was called in (the job's working directory).
# Every task of one campaign must see the same CONFIG, TRIALS, SEED and POLICY.
#SBATCH --job-name=mend-campaign
#SBATCH --output=%x-%A_%a.out
set -euo pipefail

die() { echo "campaign.sbatch: error: $*" >&2; exit 2; }
# need VAR EXAMPLE: VAR must be set and non-empty
need() { [ -n "${!1:-}" ] || die "$1 is not set (e.g. $2); see the top of tools/slurm/campaign.sbatch"; }
is_count() { [[ $1 =~ ^[0-9]+$ ]] && [ "$1" -gt 0 ]; }

need MEND MEND=build/tools/mend
need CONFIG CONFIG=bench/campaigns/standard.toml
need OUT OUT=runs/std
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] && [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ] \
  || die "not a job-array task: submit with sbatch --array=0-<N-1> (or tools/slurm/submit.sh)"
task=$SLURM_ARRAY_TASK_ID
count=$SLURM_ARRAY_TASK_COUNT
# shard I/N needs the indices 0..N-1, each once
[ "${SLURM_ARRAY_TASK_MIN:-0}" = 0 ] && [ "${SLURM_ARRAY_TASK_MAX:-$((count - 1))}" = $((count - 1)) ] \
  || die "the array must be 0-$((count - 1)) with every index, not" \
         "${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} with $count tasks"

command -v -- "$MEND" >/dev/null || die "MEND=$MEND is not an executable (working directory $PWD)"
[ -f "$CONFIG" ] || die "CONFIG=$CONFIG: no such file (working directory $PWD)"
[ -z "${TRIALS:-}" ] || is_count "$TRIALS" || die "TRIALS=$TRIALS is not a positive integer"
[ -z "${SEED:-}" ] || [[ $SEED =~ ^[0-9]+$ ]] || die "SEED=$SEED is not a non-negative integer"
jobs=${JOBS:-${SLURM_CPUS_PER_TASK:-1}}
is_count "$jobs" || die "JOBS=$jobs is not a positive integer"

args=(campaign --config "$CONFIG")
[ -z "${TRIALS:-}" ] || args+=(--trials "$TRIALS")
[ -z "${SEED:-}" ] || args+=(--seed "$SEED")
[ -z "${POLICY:-}" ] || args+=(--policy "$POLICY")
args+=(--jobs "$jobs" --shard "$task/$count" --out "$OUT/shard-$task")

echo "campaign.sbatch: job ${SLURM_ARRAY_JOB_ID:-?}_$task on $(hostname), $(date -u +%FT%TZ):" \
     "$MEND ${args[*]}"
exec "$MEND" "${args[@]}"
