#!/usr/bin/env bash
# scripts/sweep-parallel.sh FILE N OUT — runs the sweep FILE as N shards side by side on this
# machine with GNU parallel (Debian `parallel`), then merges them into OUT (wsd merge).
#
# Shard K runs `wsd run FILE --shard K/N` into OUT.shards/K (continued with --resume when that
# folder already has a meta.json, so running the script again after a crash finishes the job).
# Threads: every shard gets WSD_THREADS = max(1, cores / N) (cores from nproc) unless WSD_THREADS
# is set, so multi-threaded runs (Monte Carlo, convolution, EM) of N shards never ask for more
# threads than the machine has. Results do not depend on the thread count.
# Environment: WSD (the binary, default build/bin/wsd). Exit code: that of wsd merge (0 all runs
# ok, 1 a run failed or a shard is missing runs, 2 bad input).
set -euo pipefail
if [ $# -ne 3 ] || ! [[ $2 =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: scripts/sweep-parallel.sh FILE N OUT   (N shards with GNU parallel, merged into OUT)" >&2
  exit 2
fi
file=$1 shards=$2 out=$3
wsd=${WSD:-build/bin/wsd}
command -v parallel >/dev/null || { echo "sweep-parallel: GNU parallel is missing (apt-get install parallel)" >&2; exit 2; }
[ -x "$wsd" ] || { echo "sweep-parallel: $wsd is not an executable (set WSD)" >&2; exit 2; }
cores=$(nproc)
threads=${WSD_THREADS:-$(( cores / shards > 0 ? cores / shards : 1 ))}
parts=$out.shards
mkdir -p "$parts"

run_shard() {
  local dir=$parts/$1
  if [ -f "$dir/meta.json" ]; then
    WSD_THREADS=$threads "$wsd" run "$file" --shard "$1/$shards" --resume "$dir"
  else
    WSD_THREADS=$threads "$wsd" run "$file" --shard "$1/$shards" --out "$dir"
  fi
}
export -f run_shard
export wsd file shards parts threads
echo "sweep-parallel: $shards shards of $file, WSD_THREADS=$threads each, into $parts/" >&2
# A shard that exits 1 (some run failed) still holds every row; merge decides what is missing.
parallel --will-cite --line-buffer --jobs "$shards" run_shard ::: $(seq 0 $((shards - 1))) || true
folders=()
for ((k = 0; k < shards; ++k)); do folders+=("$parts/$k"); done
exec "$wsd" merge "$out" "${folders[@]}"
