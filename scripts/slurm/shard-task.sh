#!/usr/bin/env bash
# One task of the job array of scripts/slurm/submit.sh: shard-task.sh WSD FILE N PARTS runs shard
# K = $SLURM_ARRAY_TASK_ID of FILE into PARTS/K (resumed when PARTS/K already holds results).
# Exit 0 when the shard's rows are complete — also when some runs failed, since a failed run is a
# recorded row and must not hold back the merge — else wsd's exit code.
set -uo pipefail
wsd=$1 file=$2 shards=$3 parts=$4
k=${SLURM_ARRAY_TASK_ID:?not a Slurm array task}
dir=$parts/$k
if [ -f "$dir/meta.json" ]; then
  "$wsd" run --shard "$k/$shards" --resume "$dir" -- "$file"
else
  "$wsd" run --shard "$k/$shards" --out "$dir" -- "$file"
fi
status=$?
if [ $status -eq 1 ] && grep -q '"complete": true' "$dir/meta.json" 2>/dev/null; then exit 0; fi
exit $status
