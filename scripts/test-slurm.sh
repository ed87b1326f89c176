#!/usr/bin/env bash
# scripts/test-slurm.sh — the Slurm recipe on a real one-node Slurm on this machine: installs
# slurm-wlm and munge from Debian (root), writes a one-node configuration for localhost in a
# temporary folder, starts munged, slurmctld and slurmd, submits a 3-shard sweep plus its merge
# with scripts/slurm/submit.sh, waits, checks that the merged rows equal an unsharded run of the
# same sweep (apart from timing columns), and stops the daemons it started.
# Environment: WSD (default build/bin/wsd), WSD_SLURM_TIMEOUT (seconds, default 180).
# Exit code 0 pass, 1 fail, 2 this machine cannot run the daemons (the reason is printed).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
wsd=$(realpath "${WSD:-build/bin/wsd}")
timeout_s=${WSD_SLURM_TIMEOUT:-180}
[ "$(id -u)" -eq 0 ] || { echo "test-slurm: needs root (installs packages, starts daemons)" >&2; exit 2; }
missing=()
for package in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >/dev/null
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

work=$(mktemp -d /tmp/wsd-slurm.XXXXXX)
chmod 755 "$work"  # munged runs as the munge user
host=$(hostname -s)
pids=()
stop() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  rm -rf "$work"
}
trap stop EXIT
cannot() { echo "test-slurm: this machine cannot run Slurm: $*" >&2; exit 2; }

# munge: a private key and socket, so a system munged (if any) is left alone.
mkdir -p "$work/munge"
chown munge: "$work/munge" 2>/dev/null || true
chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chown munge: "$work/munge/munge.key" 2>/dev/null || true
chmod 400 "$work/munge/munge.key"
socket=$work/munge/munge.socket
# --force: /tmp is world-writable (sticky), which munged otherwise refuses for its socket folder.
runuser -u munge -- /usr/sbin/munged --force --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/seed" \
  || cannot "munged did not start ($(tail -1 "$work/munge/munged.log" 2>/dev/null))"
sleep 0.5
pids+=("$(cat "$work/munge/munged.pid")")

mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=wsdtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=4000 State=UNKNOWN
PartitionName=wsd Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
/usr/sbin/slurmctld -i || cannot "slurmctld did not start: $(tail -2 "$work/slurmctld.log" 2>/dev/null | tr '\n' ' ')"
sleep 1
[ -f "$work/slurmctld.pid" ] && pids+=("$(cat "$work/slurmctld.pid")")
/usr/sbin/slurmd || cannot "slurmd did not start: $(tail -2 "$work/slurmd.log" 2>/dev/null | tr '\n' ' ')"
sleep 1
[ -f "$work/slurmd.pid" ] && pids+=("$(cat "$work/slurmd.pid")")
for _ in $(seq 30); do
  sinfo -h -o %T 2>/dev/null | grep -qE "idle|mixed" && break
  sleep 1
done
sinfo -h -o %T 2>/dev/null | grep -qE "idle|mixed" ||
  cannot "the node never became idle: $(sinfo -h -o '%T %E' 2>&1 | head -1); slurmd: $(tail -2 "$work/slurmd.log" 2>/dev/null | tr '\n' ' ')"

cat > "$work/sweep.yaml" <<'YAML'
kind: moments
name: slurm_test
robots: [planar-2]
orders: [2]
backends: [exact, {name: monte-carlo, samples: [2000, 4000]}]
repetitions: 2
seed: 3
sweep:
  robots[0]: [planar-2, planar-3, planar-4]
YAML
"$wsd" run "$work/sweep.yaml" --out "$work/whole" 2>/dev/null
read -r array merge < <(WSD="$wsd" scripts/slurm/submit.sh "$work/sweep.yaml" 3 "$work/merged" --time 00:05:00 --cpus 1 --mem 500M)
echo "test-slurm: array job $array, merge job $merge" >&2
deadline=$((SECONDS + timeout_s))
while squeue -h -j "$array,$merge" 2>/dev/null | grep -q .; do
  [ $SECONDS -lt $deadline ] || { echo "test-slurm: FAIL: jobs still queued after ${timeout_s}s: $(squeue -h 2>&1 | head -3)" >&2; exit 1; }
  sleep 1
done
[ -f "$work/merged/rows.csv" ] || { echo "test-slurm: FAIL: no merged rows; $(cat "$work"/merged.shards/slurm-*.out 2>/dev/null | tail -3)" >&2; exit 1; }
/usr/bin/python3 - "$work/whole/rows.csv" "$work/merged/rows.csv" <<'PY'
import csv, sys
def rows(path):
    with open(path) as f:
        reader = csv.DictReader(f)
        return [{k: v for k, v in r.items() if not k.endswith("time_s")} for r in reader]
whole, merged = rows(sys.argv[1]), rows(sys.argv[2])
if whole != merged or len(whole) != 18:
    sys.exit(f"test-slurm: FAIL: merged rows differ from the unsharded run ({len(merged)} vs {len(whole)} rows)")
print(f"test-slurm: PASS: 3 Slurm shards + merge = the unsharded {len(whole)} rows", file=sys.stderr)
PY
