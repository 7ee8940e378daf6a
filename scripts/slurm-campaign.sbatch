#!/usr/bin/env bash
# A sharded `imsmc diff` campaign on a Slurm cluster: a job array of shards, then one merge job
# that starts only when every shard succeeded (docs/cli.md, "Differential campaigns").
#
#   scripts/slurm-campaign.sbatch submit     submit the array and the dependent merge (prints both job ids)
#   sbatch scripts/slurm-campaign.sbatch     the array alone (one shard per array task)
#   sbatch --dependency=afterok:JOBID --wrap "scripts/slurm-campaign.sbatch merge"
#
# Parameters, from the environment (sbatch passes it on to the jobs):
#   IMSMC_LAW           law or core, or all (default all)
#   IMSMC_CASES         cases per core of the whole campaign (default 100000000)
#   IMSMC_SEED          seed (default 7)
#   IMSMC_SHARDS        shard count; default SLURM_ARRAY_TASK_COUNT in a task, 16 for submit.
#                       Set it when re-running some tasks only (sbatch --array=3,7 ...).
#   IMSMC_CAMPAIGN_DIR  where shard-<i>.json and campaign.json go (default campaign)
#   IMSMC               the imsmc executable (default: imsmc on PATH)
# Task i runs shard SLURM_ARRAY_TASK_ID / IMSMC_SHARDS with SLURM_CPUS_PER_TASK threads. A shard
# that finds mismatches (exit 1) has still written its summary, so it counts as done: the merge
# reports the mismatches (exit 1). Any other failure fails the task, and the merge never starts.
#SBATCH --job-name=imsmc-campaign
#SBATCH --array=0-15
#SBATCH --cpus-per-task=2
#SBATCH --output=imsmc-campaign-%A_%a.out
set -euo pipefail

imsmc=${IMSMC:-imsmc}
dir=${IMSMC_CAMPAIGN_DIR:-campaign}

run_shard() {
  local id=${SLURM_ARRAY_TASK_ID:?run as a Slurm array task (sbatch --array=...), or set SLURM_ARRAY_TASK_ID}
  local count=${IMSMC_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?set IMSMC_SHARDS or SLURM_ARRAY_TASK_COUNT}}
  mkdir -p "$dir"
  local rc=0
  "$imsmc" diff --law "${IMSMC_LAW:-all}" --cases "${IMSMC_CASES:-100000000}" --seed "${IMSMC_SEED:-7}" \
    --shard "$id/$count" --threads "${SLURM_CPUS_PER_TASK:-0}" --out "$dir/shard-$id.json" >/dev/null || rc=$?
  if [[ $rc -eq 1 ]]; then
    echo "slurm-campaign: shard $id/$count found mismatches; the merge reports them" >&2
    rc=0
  fi
  return "$rc"
}

merge() {
  "$imsmc" diff --merge "$dir"/shard-*.json --out "$dir/campaign.json"
}

submit() {
  local script shards array_job
  script=$(realpath "${BASH_SOURCE[0]}")
  shards=${IMSMC_SHARDS:-16}
  export IMSMC_SHARDS=$shards
  array_job=$(sbatch --parsable --array="0-$((shards - 1))" "$script" shard)
  # --wrap: the merge job must not read this file's #SBATCH --array line.
  sbatch --parsable --dependency="afterok:${array_job%%;*}" --job-name=imsmc-campaign-merge \
    --output=imsmc-campaign-merge-%j.out --wrap "bash $(printf '%q' "$script") merge"
  echo "slurm-campaign: array job $array_job, merge into $dir/campaign.json after it" >&2
}

case "${1:-shard}" in
  shard) run_shard ;;
  merge) merge ;;
  submit) submit ;;
  *) echo "usage: slurm-campaign.sbatch [shard|merge|submit]" >&2; exit 2 ;;
esac
