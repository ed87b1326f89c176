# Sourced by scripts/sweep-parallel.sh and scripts/slurm/submit.sh, which define `fail` (one line on
# stderr, exit 2). The checks both make before any shard is started or queued:
#   resolve_wsd            sets `wsd` to the absolute path of the binary: $WSD, else this
#                          repository's build/bin/wsd, else `wsd` on PATH
#   refuse_shard_folders   OUT and OUT.shards must be folders or absent, never symlinks, and OUT
#                          empty (merge would refuse it after every shard ran) (sets `parts`)
#   read_run_count         validates FILE by a bounded `wsd run --list` (exit 2 on bad input), sets
#                          `total` to its run count and refuses N > total
# They read and set the callers' variables wsd, file, shards, out, parts, total.
shard_common_repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

resolve_wsd() {
  if [ -n "${WSD:-}" ]; then
    wsd=$(realpath -m -- "$WSD")
  elif [ -x "$shard_common_repo/build/bin/wsd" ]; then
    wsd=$shard_common_repo/build/bin/wsd
  else
    wsd=$(command -v wsd) || fail "no wsd binary: build it (scripts/setup.sh) or set WSD"
  fi
  [ -x "$wsd" ] && [ -f "$wsd" ] || fail "$wsd is not an executable (set WSD)"
}

refuse_shard_folders() {
  parts=$out.shards
  local path
  for path in "$out" "$parts"; do
    if [ -L "$path" ] || { [ -e "$path" ] && [ ! -d "$path" ]; }; then
      fail "'$path' is a symlink or not a folder; refusing to use it"
    fi
  done
  if [ -d "$out" ] && [ -n "$(ls -A -- "$out")" ]; then
    fail "OUT: '$out' is not empty (wsd merge would refuse it once every shard had run); choose a new folder"
  fi
}

read_run_count() {
  local listing
  listing=$("$wsd" run --list --shard 0/"$shards" -- "$file" | tail -n 1) || exit 2
  total=$(sed -n 's/^# [0-9]* of \([0-9]*\) runs.*$/\1/p; s/^# \([0-9]*\) runs$/\1/p' <<<"$listing")
  [ -n "$total" ] || fail "cannot read the run count of $file from wsd run --list ('$listing')"
  [ "$shards" -le "$total" ] || fail "N: $shards shards for $total runs; give N <= $total"
}
