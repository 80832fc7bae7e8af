#!/usr/bin/env bash
# Slurm job array wrapper for gdch sweep (docs/cluster.md).
# Usage: sbatch --array=1-N scripts/slurm-sweep.sh OUT_DIR SCENARIO... [-- extra gdch sweep options]
#SBATCH --job-name=gdch-sweep
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=02:00:00
#SBATCH --output=gdch-sweep-%A_%a.log
set -euo pipefail

out=${1:?usage: sbatch --array=1-N scripts/slurm-sweep.sh OUT_DIR SCENARIO... [-- options]}
shift
scenarios=()
while [[ $# -gt 0 && "$1" != "--" ]]; do
  scenarios+=("$1")
  shift
done
[[ $# -gt 0 ]] && shift
[[ ${#scenarios[@]} -gt 0 ]] || { echo "no scenario given" >&2; exit 2; }

task=${SLURM_ARRAY_TASK_ID:?run this as a Slurm job array}
count=${SLURM_ARRAY_TASK_COUNT:?run this as a Slurm job array}
gdch=${GDCH:-build/app/gdch}
mkdir -p "$out"
exec "$gdch" sweep "${scenarios[@]}" --shard "$task/$count" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$out/shard-$task" "$@"
