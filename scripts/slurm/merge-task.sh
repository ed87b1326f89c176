#!/usr/bin/env bash
# The merge job of scripts/slurm/submit.sh: merge-task.sh WSD OUT N PARTS runs
# `wsd merge OUT PARTS/0 … PARTS/N-1` (the folder list built here, so the job's command line stays
# short for any N).
set -euo pipefail
wsd=$1 out=$2 shards=$3 parts=$4
folders=()
for ((k = 0; k < shards; ++k)); do folders+=("$parts/$k"); done
exec "$wsd" merge -- "$out" "${folders[@]}"
