#!/usr/bin/env bash
# Stands up a real single-node Slurm (Debian's slurmctld, slurmd and munge; no systemd) in a
# temporary folder and checks tools/slurm against it:
#  1. a 4-shard job array of a 12-trial study plus its merge job gives, byte for byte, the
#     trials.jsonl of one unsharded `corridor-sim study` run;
#  2. a failing shard leaves the merge job CANCELLED (not pending, not completed), and
#     tools/slurm/wait.sh reports that with a non-zero exit.
# The shards here run on one node; on a mixed cluster the bytes agree as long as every node is of
# the reference arithmetic class (x86-64-v3), which merge checks (tests/tools/arithmetic_class_test).
# Installs the Slurm packages when missing (tools/deps.sh: services never started, nothing
# removed); exits 77, which CTest reports as skipped, when they cannot be had, or when slurmd
# cannot start for a reason of the machine (no cgroup file system, as in some containers).
#   tests/tools/slurm_study_test.sh CORRIDOR_SIM SOURCE_DIR
set -euo pipefail

readonly kSkip=77
# A hang guard, far above the normal minute: a stuck job fails the test here, where the trap still
# stops the daemons, rather than at CTest's timeout, which kills this script outright.
readonly kHangGuard=300
exe=$(realpath "$1")
export CORRIDOR_SIM="$exe"  # for tools/slurm/submit.sh
src=$(realpath "$2")
study="$src/tests/data/slurm/short_study.yaml"

skip() {
  echo "SKIPPED: $*"
  exit "$kSkip"
}
fail() {
  echo "FAIL: $*"
  exit 1
}

# shellcheck source=../../tools/deps.sh
source "$src/tools/deps.sh"
corridor_install_slurm_packages || skip "the Slurm packages (${CORRIDOR_SLURM_PACKAGES[*]}) cannot be installed"
for tool in munged munge slurmctld slurmd sbatch scontrol sinfo; do
  command -v "$tool" >/dev/null || skip "$tool is not on PATH after installing the Slurm packages"
done
if [ "$(id -u)" -ne 0 ]; then
  # slurmd must run as root to start jobs as their owner.
  skip "needs root to run slurmd"
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/corridor-slurm.XXXXXX")
pids=()
# Daemons are stopped by the pids this script started them with, never by name: another Slurm or
# munge on the machine is none of this test's business.
cleanup() {
  local status=$?
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ "$status" -ne 0 ] && [ "$status" -ne "$kSkip" ]; then
    local log
    for log in "$tmp"/log/*.log "$tmp"/run*/logs/*.out; do
      [ -f "$log" ] || continue
      echo "---- $log (last 20 lines)"
      tail -n 20 "$log"
    done
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT

# A TCP port nothing listens on, so that a second copy of this test (or a real cluster) does not
# clash with this one.
free_port() {
  local port
  for _ in $(seq 100); do
    port=$((20000 + RANDOM % 30000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return 0
    fi
  done
  fail "no free TCP port found"
}

# Runs the command every 0.2 s, up to `tries` times, until it succeeds; fails at once when one of
# the daemons has died (its log says why).
wait_for() {
  local tries=$1 what=$2 pid
  shift 2
  for _ in $(seq "$tries"); do
    if "$@" >/dev/null 2>&1; then return 0; fi
    for pid in "${pids[@]}"; do
      kill -0 "$pid" 2>/dev/null || fail "a daemon (pid $pid) exited while waiting for $what"
    done
    sleep 0.2
  done
  fail "timed out waiting for $what"
}

mkdir -p "$tmp"/{munge,log,state,spool}
# munged wants its socket's folders searchable by all (clients of any user connect to it).
chmod 711 "$tmp" "$tmp/munge"

# munge: a private key and socket, so the test needs no /etc/munge and disturbs no running munged.
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge/munge.key"
socket="$tmp/munge/munge.socket"
munged --foreground --socket="$socket" --key-file="$tmp/munge/munge.key" \
  --log-file="$tmp/log/munged.log" --pid-file="$tmp/munge/munged.pid" \
  --seed-file="$tmp/munge/munged.seed" >"$tmp/log/munged.stdout" 2>&1 &
pids+=($!)
wait_for 50 "munged" bash -c "munge -n -S '$socket' | unmunge -S '$socket'"

ctld_port=$(free_port)
slurmd_port=$(free_port)
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((ctld_port + 1))
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=corridor-test
# slurmctld starts only on the host SlurmctldHost names: this one, reached on the loopback.
SlurmctldHost=$(uname -n | cut -d. -f1)(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
# No systemd and no cgroups here: track processes by their parent, bind nothing.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
# Without this a merge whose shard failed would stay pending forever (DependencyNeverSatisfied).
DependencyParameters=kill_invalid_depend
ReturnToService=2
SlurmdParameters=config_overrides
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -D -c -f "$SLURM_CONF" >>"$tmp/log/slurmctld.stdout" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" >>"$tmp/log/slurmd.stdout" 2>&1 &
slurmd_pid=$!
pids+=("$slurmd_pid")
node_idle() { [ "$(sinfo -h -n localhost -o %T 2>/dev/null)" = idle ]; }
# Even with proctrack/linuxproc and task/none, slurmd sets up cgroups (and may mount them, or ask
# systemd over D-Bus) before it registers; some containers allow none of that. Its first error
# of that kind, if any: the reason this machine cannot run slurmd.
slurmd_machine_problem() {
  local causes='cgroup|mount|dbus|read-only file system|permission denied|operation not permitted'
  cat "$tmp/log/slurmd.log" "$tmp/log/slurmd.stdout" 2>/dev/null |
    grep -Ei "(error|fatal).*($causes)" | head -n 1 || true
}
# Like wait_for, but slurmd that dies, or never registers, for a reason of the machine skips the
# test rather than failing it; for any other reason (this script's slurm.conf, say) it fails.
for ((try = 0; ; ++try)); do
  node_idle && break
  if ! kill -0 "$slurmd_pid" 2>/dev/null || [ "$try" -ge 150 ]; then
    problem=$(slurmd_machine_problem)
    [ -z "$problem" ] || skip "slurmd cannot start on this machine: $problem"
    kill -0 "$slurmd_pid" 2>/dev/null || fail "slurmd exited before its node registered"
    fail "timed out waiting for the node to register as idle"
  fi
  for pid in "${pids[@]}"; do
    kill -0 "$pid" 2>/dev/null || fail "a daemon (pid $pid) exited while waiting for the node"
  done
  sleep 0.2
done
echo "[${SECONDS} s] slurm up: $(sinfo -h -o '%P %D %T %C')"

# 1. Sharded on Slurm equals unsharded, byte for byte.
"$exe" study "$study" --threads 2 --out "$tmp/serial" >"$tmp/log/serial.log" 2>&1 ||
  fail "the unsharded study failed: $(tail -n 5 "$tmp/log/serial.log")"
read -r array merge < <(bash "$src/tools/slurm/submit.sh" --parsable "$study" 4 "$tmp/run1")
echo "[${SECONDS} s] unsharded run done; submitted array $array, merge $merge"
timeout "$kHangGuard" bash "$src/tools/slurm/wait.sh" --poll 0.5 "$array" "$merge" ||
  fail "the sharded study did not complete"
cmp "$tmp/serial/trials.jsonl" "$tmp/run1/merged/trials.jsonl" ||
  fail "merged trials.jsonl differs from the unsharded run"
for file in summary.csv report.md sweep.png; do
  cmp "$tmp/serial/$file" "$tmp/run1/merged/$file" ||
    fail "merged $file differs from the unsharded run"
done
trials=$(wc -l <"$tmp/run1/merged/trials.jsonl")
[ "$trials" -eq 12 ] || fail "expected 12 trials, merged $trials"
echo "[${SECONDS} s] ok: 4 shards merged into the same $trials trials as the unsharded run"

# 2. A failing shard: shard 2 cannot create its output folder (a file is in the way), exits 2,
# and the merge that depended on it must end CANCELLED. One trial per condition keeps it short.
mkdir -p "$tmp/run2"
touch "$tmp/run2/shard-2"
read -r array merge < <(bash "$src/tools/slurm/submit.sh" --parsable "$study" 4 "$tmp/run2" --trials 1)
echo "[${SECONDS} s] submitted array $array, merge $merge (shard 2 must fail)"
if states=$(timeout "$kHangGuard" bash "$src/tools/slurm/wait.sh" --poll 0.5 "$array" "$merge"); then
  fail "wait.sh exited 0 although shard 2 failed: $states"
fi
echo "$states"
grep -Eq "^${array}_2 FAILED$" <<<"$states" || fail "shard 2 did not end FAILED"
grep -Eq "^${array}_0 COMPLETED$" <<<"$states" || fail "shard 0 did not end COMPLETED"
grep -Eq "^$merge CANCELLED$" <<<"$states" || fail "the merge job did not end CANCELLED"
[ ! -e "$tmp/run2/merged" ] || fail "the merge ran although a shard failed"
echo "[${SECONDS} s] ok: a failing shard cancels the merge, and wait.sh says so"
