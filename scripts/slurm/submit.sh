#!/usr/bin/env bash
# scripts/slurm/submit.sh [--] FILE N OUT [--time HH:MM:SS] [--cpus C] [--mem MEM] [--partition P]
#                          [--account A] [-- EXTRA SBATCH ARGUMENTS...]
# Submits the sweep FILE to Slurm as a job array of N tasks — task K runs
# `wsd run FILE --shard K/N` into OUT.shards/K (resumed when that folder already holds results, so
# a requeued or resubmitted task finishes its shard) — and a merge job that starts when every
# task has succeeded (--dependency=afterok:ARRAY) and writes OUT with `wsd merge`
# (scripts/slurm/merge-task.sh, which lists the N shard folders itself, so no command line grows
# with N).
# Before anything is queued, every argument is checked and the whole config is validated by a
# bounded `wsd run --list` (exit 2, nothing queued); N must be 1 … min(runs, the cluster's
# MaxArraySize − 1). If the merge job cannot be queued, the array job is cancelled.
# Resources per task: --time (default 01:00:00), --cpus (default 1; also WSD_THREADS of the task),
# --mem (default 2G), --partition, --account; anything after the second `--` goes to both sbatch
# calls. Environment: WSD (the binary; default build/bin/wsd of this repository, else `wsd` on
# PATH). Prints "ARRAY_JOB_ID MERGE_JOB_ID".
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
usage() { echo "usage: scripts/slurm/submit.sh [--] FILE N OUT [--time T] [--cpus C] [--mem M] [--partition P] [--account A] [-- SBATCH ARGS]" >&2; exit 2; }
fail() { echo "slurm/submit: $*" >&2; exit 2; }
case "${1:-}" in
  -h | --help) sed -n '2,17p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
  --) shift ;;
  -*) usage ;;
esac
[ $# -ge 3 ] || usage
[[ $2 =~ ^[1-9][0-9]{0,5}$ ]] || fail "N: '$2' is not an integer in 1 ... 999999"
[ -n "$1" ] && [ -n "$3" ] || fail "FILE and OUT must not be empty"
[ -f "$1" ] || fail "FILE: '$1' is not a regular file"
file=$(realpath -- "$1") shards=$2 out=$(realpath -m -s -- "$3")  # OUT's own name: a symlink stays visible
shift 3
time_limit=01:00:00 cpus=1 mem=2G options=()
while [ $# -gt 0 ]; do
  case $1 in
    --time | --cpus | --mem | --partition | --account)
      [ $# -ge 2 ] && [ -n "$2" ] || fail "$1: needs a value"
      case $1 in
        --time) [[ $2 =~ ^([0-9]+-)?[0-9]{1,3}(:[0-5][0-9]){0,2}$ ]] || fail "--time: '$2' is not a Slurm time ([D-]HH[:MM[:SS]])"; time_limit=$2 ;;
        --cpus) [[ $2 =~ ^[1-9][0-9]{0,3}$ ]] || fail "--cpus: '$2' is not an integer in 1 ... 9999"; cpus=$2 ;;
        --mem) [[ $2 =~ ^[1-9][0-9]{0,8}[KMGT]?$ ]] || fail "--mem: '$2' is not a size (e.g. 500M, 2G)"; mem=$2 ;;
        --partition) [[ $2 =~ ^[A-Za-z0-9_.,-]+$ ]] || fail "--partition: '$2' is not a partition name"; options+=("--partition=$2") ;;
        --account) [[ $2 =~ ^[A-Za-z0-9_.-]+$ ]] || fail "--account: '$2' is not an account name"; options+=("--account=$2") ;;
      esac
      shift 2 ;;
    --) shift; options+=("$@"); break ;;
    *) fail "unknown argument '$1' (see --help)" ;;
  esac
done
source "$here/../shard-common.sh"
resolve_wsd
refuse_shard_folders
# The whole config, bounded like a run: bad input fails here, before anything is queued.
read_run_count
max_array=""
if command -v scontrol >/dev/null; then
  max_array=$(scontrol show config 2>/dev/null | sed -n 's/^MaxArraySize *= *\([0-9]*\).*/\1/p') || true
fi
max_array=${max_array:-1001}
[ "$shards" -lt "$max_array" ] || fail "N: $shards shards, but the cluster's MaxArraySize is $max_array (task ids 0 ... $((max_array - 1)))"
command -v sbatch >/dev/null || fail "sbatch not found (not on a Slurm login node?)"
mkdir -p -- "$parts"
name=wsd-$(basename "$(dirname "$file")")
array=$(sbatch --parsable --job-name="$name" --array=0-$((shards - 1)) --time="$time_limit" \
  --cpus-per-task="$cpus" --mem="$mem" --output="$parts/slurm-%A_%a.out" "${options[@]}" \
  --export=ALL,WSD_THREADS="$cpus" "$here/shard-task.sh" "$wsd" "$file" "$shards" "$parts")
array=${array%%;*}
if ! merge=$(sbatch --parsable --job-name="$name-merge" --dependency=afterok:"$array" --time=00:10:00 \
  --cpus-per-task=1 --mem=1G --output="$parts/slurm-merge-%j.out" "${options[@]}" \
  "$here/merge-task.sh" "$wsd" "$out" "$shards" "$parts"); then
  scancel "$array" 2>/dev/null || true
  echo "slurm/submit: the merge job could not be queued; array job $array cancelled" >&2
  exit 1
fi
merge=${merge%%;*}
echo "slurm/submit: array job $array ($shards shards into $parts/), merge job $merge into $out" >&2
echo "$array $merge"
