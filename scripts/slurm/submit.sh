#!/usr/bin/env bash
# scripts/slurm/submit.sh FILE N OUT [--time HH:MM:SS] [--cpus C] [--mem MEM] [--partition P]
#                          [--account A] [-- EXTRA SBATCH ARGUMENTS...]
# Submits the sweep FILE to Slurm as a job array of N tasks — task K runs
# `wsd run FILE --shard K/N` into OUT.shards/K (resumed when that folder already holds results, so
# a requeued or resubmitted task finishes its shard) — and a merge job that starts when every
# task has succeeded (--dependency=afterok:ARRAY) and writes OUT with `wsd merge`.
# Resources per task: --time (default 01:00:00), --cpus (default 1; also WSD_THREADS of the task),
# --mem (default 2G), --partition, --account; anything after `--` goes to both sbatch calls.
# Environment: WSD (the binary, default build/bin/wsd). Prints "ARRAY_JOB_ID MERGE_JOB_ID".
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
usage() { echo "usage: scripts/slurm/submit.sh FILE N OUT [--time T] [--cpus C] [--mem M] [--partition P] [--account A] [-- SBATCH ARGS]" >&2; exit 2; }
[ $# -ge 3 ] || usage
[[ $2 =~ ^[1-9][0-9]*$ ]] || usage
file=$(realpath "$1") shards=$2 out=$(realpath -m "$3")
shift 3
time_limit=01:00:00 cpus=1 mem=2G options=()
while [ $# -gt 0 ]; do
  case $1 in
    --time) time_limit=$2; shift 2 ;;
    --cpus) cpus=$2; shift 2 ;;
    --mem) mem=$2; shift 2 ;;
    --partition) options+=("--partition=$2"); shift 2 ;;
    --account) options+=("--account=$2"); shift 2 ;;
    --) shift; options+=("$@"); break ;;
    *) usage ;;
  esac
done
wsd=$(realpath "${WSD:-build/bin/wsd}")
[ -x "$wsd" ] || { echo "slurm/submit: $wsd is not an executable (set WSD)" >&2; exit 2; }
[ -f "$file" ] || { echo "slurm/submit: $file: no such file" >&2; exit 2; }
"$wsd" run "$file" --list --shard 0/"$shards" >/dev/null  # bad input fails here, before anything is queued
parts=$out.shards
mkdir -p "$parts"
name=wsd-$(basename "$(dirname "$file")")
array=$(sbatch --parsable --job-name="$name" --array=0-$((shards - 1)) --time="$time_limit" \
  --cpus-per-task="$cpus" --mem="$mem" --output="$parts/slurm-%A_%a.out" "${options[@]}" \
  --export=ALL,WSD_THREADS="$cpus" "$here/shard-task.sh" "$wsd" "$file" "$shards" "$parts")
array=${array%%;*}
folders=()
for ((k = 0; k < shards; ++k)); do folders+=("$parts/$k"); done
merge=$(sbatch --parsable --job-name="$name-merge" --dependency=afterok:"$array" --time=00:10:00 \
  --cpus-per-task=1 --mem=1G --output="$parts/slurm-merge-%j.out" "${options[@]}" \
  --wrap="$(printf '%q ' "$wsd" merge "$out" "${folders[@]}")")
merge=${merge%%;*}
echo "slurm/submit: array job $array ($shards shards into $parts/), merge job $merge into $out" >&2
echo "$array $merge"
