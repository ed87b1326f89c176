#!/usr/bin/env bash
# clang-format (the repository's .clang-format) over every C++ file of src/, tests/, bench/, fuzz/
# and python/: `scripts/format.sh` rewrites them, `scripts/format.sh --check` lists the files that
# differ and exits 1 if any does (ctest runs it as `structure.format`).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
command -v clang-format >/dev/null || { echo "format: clang-format is not installed (scripts/setup.sh installs it)" >&2; exit 2; }
mapfile -t files < <(find src tests bench fuzz python -type f \( -name '*.h' -o -name '*.cc' \) | sort)
if [ "${1:-}" = "--check" ]; then
  differ=()
  for file in "${files[@]}"; do
    clang-format --dry-run --Werror "$file" >/dev/null 2>&1 || differ+=("$file")
  done
  if [ ${#differ[@]} -gt 0 ]; then
    echo "format: ${#differ[@]} of ${#files[@]} files differ from .clang-format (run scripts/format.sh): ${differ[*]}" >&2
    exit 1
  fi
  echo "format: ${#files[@]} files match .clang-format" >&2
else
  clang-format -i "${files[@]}"
fi
