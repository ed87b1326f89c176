#!/usr/bin/env bash
# scripts/sweep-parallel.sh [--] FILE N OUT — runs the sweep FILE as N shards side by side on this
# machine with GNU parallel (Debian `parallel`), then merges them into OUT (wsd merge).
#
# Before anything runs, every argument is checked and the whole config is validated by a bounded
# `wsd run --list` (bad input: exit 2, nothing started); N must be 1 … min(runs, 10000), and at most
# `nproc` shards run at once. Paths may start with '-' (give `--` first when FILE does).
# Shard K runs `wsd run FILE --shard K/N` into OUT.shards/K (continued with --resume when that
# folder already has a meta.json, so running the script again after a crash finishes the job).
# Threads: every shard gets WSD_THREADS = max(1, cores / N) (cores from nproc) unless WSD_THREADS
# is set, so multi-threaded runs (Monte Carlo, convolution, EM) of N shards never ask for more
# threads than the machine has. Results do not depend on the thread count.
# Environment: WSD (the binary; default build/bin/wsd of this repository, else `wsd` on PATH).
# Exit code: that of wsd merge (0 all runs ok, 1 a run failed or a shard is missing runs, 2 bad input).
set -euo pipefail
usage() {
  echo "usage: scripts/sweep-parallel.sh [--] FILE N OUT   (N shards with GNU parallel, merged into OUT)" >&2
  exit 2
}
fail() {
  echo "sweep-parallel: $*" >&2
  exit 2
}
case "${1:-}" in
  -h | --help) sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
  --) shift ;;
  -*) usage ;;
esac
[ $# -eq 3 ] || usage
file=$1 shards=$2 out=$3
[[ $shards =~ ^[1-9][0-9]{0,5}$ ]] && [ "$shards" -le 10000 ] || fail "N: '$shards' is not an integer in 1 ... 10000"
[ -n "$out" ] || fail "OUT: an empty path"
source "$(dirname "${BASH_SOURCE[0]}")/shard-common.sh"
resolve_wsd
command -v parallel >/dev/null || fail "GNU parallel is missing (apt-get install parallel)"
[ -f "$file" ] || fail "FILE: '$file' is not a regular file"
refuse_shard_folders
# The whole config, bounded like a run: bad input fails here, before any shard starts.
read_run_count
cores=$(nproc)
threads=${WSD_THREADS:-$(( cores / shards > 0 ? cores / shards : 1 ))}
jobs=$(( shards < cores ? shards : cores ))
mkdir -p -- "$parts"

run_shard() {
  local dir=$parts/$1
  if [ -f "$dir/meta.json" ]; then
    WSD_THREADS=$threads "$wsd" run --shard "$1/$shards" --resume "$dir" -- "$file"
  else
    WSD_THREADS=$threads "$wsd" run --shard "$1/$shards" --out "$dir" -- "$file"
  fi
}
export -f run_shard
export wsd file shards parts threads
echo "sweep-parallel: $shards shards of $file ($total runs), $jobs at once, WSD_THREADS=$threads each, into $parts/" >&2
# A shard that exits 1 (some run failed) still holds every row; merge decides what is missing.
seq 0 $((shards - 1)) | parallel --will-cite --line-buffer --jobs "$jobs" run_shard || true
folders=()
for ((k = 0; k < shards; ++k)); do folders+=("$parts/$k"); done
exec "$wsd" merge -- "$out" "${folders[@]}"
