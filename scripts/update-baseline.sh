#!/usr/bin/env bash
# Records the committed instruction-count baseline of this machine's toolchain (README,
# "Regression gate"): scripts/bench.sh --mode instructions into results/baselines/<toolchain>/,
# where <toolchain> is the id bench.sh derives from the compiler, its code-generation flags and
# the Debian library versions. Commit the folder afterwards. Extra arguments go to bench.sh
# (e.g. --filter REGEX to try it on one case; a filtered baseline gates only those cases).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mkdir -p results/baselines
staging=$(mktemp -d results/baselines/recording.tmp.XXXXXX)
trap 'rm -rf "$staging"' EXIT
bash scripts/bench.sh --mode instructions --out "$staging/run" "$@"
toolchain=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["toolchain"])' "$staging/run/meta.json")
rm -rf "results/baselines/$toolchain"
mv "$staging/run" "results/baselines/$toolchain"
echo "update-baseline.sh: recorded results/baselines/$toolchain (commit it: git add results/baselines/$toolchain)" >&2
for other in results/baselines/*/; do
  other=${other%/}
  [ "$other" = "results/baselines/$toolchain" ] || [ "$other" = "$staging" ] ||
    echo "update-baseline.sh: note: $other is another toolchain's baseline (git rm -r it if that toolchain is gone)" >&2
done
