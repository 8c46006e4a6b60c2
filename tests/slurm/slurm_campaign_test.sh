#!/usr/bin/env bash
# Tests for tools/slurm/ (campaign.sbatch, merge.sbatch, submit.sh; falsify.sh,
# falsify-shard.sbatch) on a real Slurm cluster.
#
#   tests/slurm/slurm_campaign_test.sh MEND_BINARY SOURCE_DIR
#
# Starts munged, slurmctld and slurmd for a one-node cluster on localhost, every file of them
# under a temporary directory; submits bench/campaigns/smoke.toml (20 trials) as a two-task
# array plus its merge job with tools/slurm/submit.sh --wait; runs the same campaign unsharded;
# and requires results.jsonl and summary.json to be byte-identical. Then a `mend falsify` search
# (ce, 40 trials in 2 iterations) through tools/slurm/falsify.sh, each iteration a two-task
# array, against the same search unsharded: falsify.jsonl, iterations.jsonl and modes.json
# byte-identical. Needs root and the Debian
# packages slurm-wlm and munge (tools/setup.sh installs them). Stops what it started by the pids
# in their pid files and removes the temporary directory, whatever happens.
set -euo pipefail

kTrials=20
kSeed=11
kShards=2
kLimitS=540  # below the CTest TIMEOUT (600 s), so that the cleanup always runs

fail() { echo "slurm_campaign_test: FAIL: $*" >&2; exit 1; }
note() { echo "slurm_campaign_test: [$((SECONDS))s] $*"; }

[ $# -eq 2 ] || fail "usage: $0 MEND_BINARY SOURCE_DIR"
mend=$(realpath -e -- "$1" 2>/dev/null) || fail "mend binary '$1' not found"
src=$(realpath -e -- "$2" 2>/dev/null) || fail "source dir '$2' not found"
[ -x "$mend" ] || fail "$mend is not executable"
config=$src/bench/campaigns/smoke.toml
[ -f "$config" ] || fail "$config not found"
[ -x "$src/tools/slurm/submit.sh" ] || fail "$src/tools/slurm/submit.sh not found or not executable"
[ "$(id -u)" = 0 ] || fail "must run as root (it starts munged, slurmctld and slurmd); CI runs as root"
export PATH=$PATH:/usr/sbin:/sbin  # the daemons, also where a non-login root shell lacks them
missing=()
for cmd in munged munge unmunge mungekey slurmctld slurmd sbatch sinfo squeue scancel runuser; do
  command -v "$cmd" >/dev/null || missing+=("$cmd")
done
[ ${#missing[@]} -eq 0 ] || fail "not installed: ${missing[*]}; install the Debian packages" \
  "slurm-wlm and munge (apt-get install --no-install-recommends slurm-wlm munge, or tools/setup.sh)"
id munge >/dev/null 2>&1 || fail "no user 'munge': reinstall the Debian package munge"

# a Slurm job environment around this test must not leak into the cluster it starts
while read -r var; do unset "$var"; done < <(compgen -e | grep -E '^(SLURM|SBATCH|SALLOC|SRUN)_' || true)

tmp=$(mktemp -d "${TMPDIR:-/tmp}/mend-slurm.XXXXXX")
chmod 755 "$tmp"  # munged runs as munge and must reach its socket
munge_dir=$tmp/munge
slurm_dir=$tmp/slurm
socket=$munge_dir/munge.socket
export SLURM_CONF=$slurm_dir/slurm.conf

#---- cleanup ---------------------------------------------------------------------------------

# daemon_pid NAME PIDFILE: print the pid in PIDFILE if that process is still NAME
daemon_pid() {
  local pid
  [ -s "$2" ] || return 1
  pid=$(cat "$2")
  [[ $pid =~ ^[0-9]+$ ]] && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$1" ] || return 1
  echo "$pid"
}

# stop_daemon NAME PIDFILE: TERM (after 10 s, KILL) the daemon of PIDFILE; wait until it is gone
stop_daemon() {
  local pid i
  pid=$(daemon_pid "$1" "$2") || return 0
  kill -TERM "$pid" 2>/dev/null || return 0
  for ((i = 0; i < 100; i++)); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  echo "slurm_campaign_test: $1 (pid $pid) ignored TERM for 10 s; killing it" >&2
  kill -KILL "$pid" 2>/dev/null || true
}

# show_logs: the daemons' and jobs' logs, for a failure
show_logs() {
  local f
  for f in "$slurm_dir"/log/*.log "$munge_dir"/munged.log "$tmp"/sharded/logs/*.out \
           "$tmp"/falsify-sharded/logs/*.out; do
    [ -f "$f" ] || continue
    echo "---- $f (last 30 lines)" >&2
    tail -n 30 "$f" >&2
  done
}

cleanup() {
  local rc=$? i
  trap - EXIT INT TERM
  if [ -n "${child:-}" ]; then  # timeout passes TERM on to its command
    kill -TERM "$child" 2>/dev/null || true
    wait "$child" 2>/dev/null || true
  fi
  [ "$rc" = 0 ] || show_logs
  # jobs first, so that no job step outlives slurmd
  if daemon_pid slurmctld "$slurm_dir/slurmctld.pid" >/dev/null \
     && [ -n "$(squeue -h -o %i 2>/dev/null)" ]; then
    scancel --quiet --user=root 2>/dev/null || true  # every job here is this test's
    for ((i = 0; i < 50; i++)); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  stop_daemon slurmd "$slurm_dir/slurmd.pid"
  stop_daemon slurmctld "$slurm_dir/slurmctld.pid"
  stop_daemon munged "$munge_dir/munged.pid"
  rm -rf -- "$tmp"
  exit "$rc"
}
trap cleanup EXIT
trap 'echo "slurm_campaign_test: FAIL: interrupted (SIGINT)" >&2; exit 130' INT
trap 'echo "slurm_campaign_test: FAIL: interrupted (SIGTERM)" >&2; exit 143' TERM

#---- cluster ---------------------------------------------------------------------------------

# port_free PORT: no TCP socket on this machine uses PORT
port_free() {
  local hex
  hex=$(printf '%04X' "$1")
  ! awk -v h="$hex" 'FNR > 1 { split($2, a, ":"); if (a[2] == h) found = 1 } END { exit !found }' \
    /proc/net/tcp /proc/net/tcp6 2>/dev/null
}

# wait_for SECONDS COMMAND...: poll COMMAND every 0.2 s until it succeeds
wait_for() {
  local limit=$1 i
  shift
  for ((i = 0; i < limit * 5; i++)); do
    "$@" && return 0
    sleep 0.2
  done
  return 1
}

start_munge() {
  # munged insists on its socket's directory being reachable by all and writable only by it
  install -d -o munge -g munge -m 755 "$munge_dir"
  [ ${#socket} -lt 100 ] || fail "munge socket path too long (${#socket} chars): set a shorter TMPDIR"
  runuser -u munge -- mungekey --create --keyfile="$munge_dir/munge.key" \
    || fail "mungekey could not create $munge_dir/munge.key"
  runuser -u munge -- munged --socket="$socket" --key-file="$munge_dir/munge.key" \
    --pid-file="$munge_dir/munged.pid" --log-file="$munge_dir/munged.log" \
    --seed-file="$munge_dir/munged.seed" || fail "munged did not start"
  wait_for 10 test -s "$munge_dir/munged.pid" || fail "munged wrote no pid file"
  munge -n -S "$socket" | unmunge -S "$socket" | grep -q '^STATUS: *Success' \
    || fail "munge -n | unmunge does not say Success"
}

write_slurm_conf() {
  local node port i
  # this machine's CPUs, sockets, cores, threads and memory, as slurmd sees them
  node=$(slurmd -C 2>/dev/null | sed -n 's/^NodeName=[^ ]* /NodeName=localhost /p' | head -n 1)
  [ -n "$node" ] || node="NodeName=localhost CPUs=$(nproc) RealMemory=1000"
  # addresses, not names: a fresh Debian root may have no /etc/hosts to resolve "localhost"
  node="$node NodeAddr=127.0.0.1 NodeHostname=localhost"
  for ((i = 0; i < 100; i++)); do
    port=$((20000 + RANDOM % 30000))
    port_free "$port" && port_free $((port + 1)) && break
  done
  mkdir -p "$slurm_dir/state" "$slurm_dir/spool" "$slurm_dir/log"
  : > "$slurm_dir/plugstack.conf"
  printf '#!/bin/sh\nexit 0\n' > "$slurm_dir/mail" && chmod 755 "$slurm_dir/mail"
  cat > "$SLURM_CONF" <<EOF
ClusterName=mendtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
MailProg=$slurm_dir/mail
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
PlugStackConfig=$slurm_dir/plugstack.conf
StateSaveLocation=$slurm_dir/state
SlurmdSpoolDir=$slurm_dir/spool
SlurmctldPidFile=$slurm_dir/slurmctld.pid
SlurmdPidFile=$slurm_dir/slurmd.pid
SlurmctldLogFile=$slurm_dir/log/slurmctld.log
SlurmdLogFile=$slurm_dir/log/slurmd.log
$node State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
}

node_idle() { [ "$(sinfo -h -n localhost -o %t 2>/dev/null)" = idle ]; }

start_slurm() {
  slurmctld -c || fail "slurmctld did not start"
  wait_for 10 test -s "$slurm_dir/slurmctld.pid" || fail "slurmctld wrote no pid file"
  slurmd -N localhost || fail "slurmd did not start"
  wait_for 10 test -s "$slurm_dir/slurmd.pid" || fail "slurmd wrote no pid file"
  wait_for 30 node_idle || fail "node localhost not idle after 30 s: $(sinfo -N 2>&1 | tail -n +2)"
}

#---- test ------------------------------------------------------------------------------------

# bounded COMMAND...: run COMMAND within the time left, in the background so that a signal to
# this script is handled at once (cleanup stops it)
child=
bounded() {
  local rc=0
  timeout "$((kLimitS - SECONDS))" "$@" &
  child=$!
  wait "$child" || rc=$?
  child=
  return "$rc"
}

note "starting munged, slurmctld, slurmd under $tmp"
start_munge
write_slurm_conf
start_slurm
note "cluster up: $(sinfo -h -o '%P %D %t %c CPUs')"

cd "$src"
sharded=$tmp/sharded
direct=$tmp/direct
note "submitting $kShards shards of $kTrials trials and the merge job (submit.sh --wait)"
MEND=$mend CONFIG=$config OUT=$sharded TRIALS=$kTrials SEED=$kSeed \
  bounded "$src/tools/slurm/submit.sh" --shards "$kShards" --wait \
  || fail "the Slurm campaign did not succeed (submit.sh exit status $?)"
note "Slurm campaign done"
for ((i = 0; i < kShards; i++)); do
  [ -s "$sharded/shard-$i/results.jsonl" ] || fail "shard $i wrote no $sharded/shard-$i/results.jsonl"
done
[ ! -e "$sharded/shard-$kShards" ] || fail "a shard $kShards exists: the array ran more than $kShards tasks"
[ -s "$sharded/campaign/report.html" ] || fail "the merge job wrote no report.html"

note "running the same campaign unsharded"
bounded "$mend" campaign --config "$config" --trials "$kTrials" --seed "$kSeed" \
  --jobs "$(nproc)" --out "$direct" || fail "the unsharded campaign failed (exit status $?)"
note "unsharded campaign done"

for f in results.jsonl summary.json; do
  [ -s "$direct/$f" ] || fail "the unsharded run wrote no $f"
  if ! cmp "$direct/$f" "$sharded/campaign/$f"; then
    diff "$direct/$f" "$sharded/campaign/$f" | head -n 20 >&2 || true
    fail "$f: merged shards differ from the unsharded run"
  fi
done
note "PASS: results.jsonl and summary.json of $kShards merged shards are byte-identical to" \
     "the unsharded run"

falsify=(--config "$config" --method ce --budget 40 --ce-samples 20 --seed 2 --no-pictures)
note "a falsify search, each iteration a job array of $kShards tasks (falsify.sh)"
MEND=$mend OUT=$tmp/falsify-sharded bounded "$src/tools/slurm/falsify.sh" --shards "$kShards" \
  -- "${falsify[@]}" || fail "the Slurm falsify search did not succeed (falsify.sh exit status $?)"
[ -n "$(ls "$tmp"/falsify-sharded/logs/falsify-1-*.out 2>/dev/null)" ] \
  || fail "falsify.sh ran no array for iteration 1 (no $tmp/falsify-sharded/logs/falsify-1-*.out)"
note "running the same search unsharded"
bounded "$mend" falsify "${falsify[@]}" --jobs "$(nproc)" --out "$tmp/falsify-direct" \
  || fail "the unsharded search failed (exit status $?)"
for f in falsify.jsonl iterations.jsonl modes.json; do
  [ -s "$tmp/falsify-direct/$f" ] || fail "the unsharded search wrote no $f"
  # modes.json names its directory in the replay commands
  if ! cmp <(sed "s|$tmp/falsify-direct|DIR|g" "$tmp/falsify-direct/$f") \
           <(sed "s|$tmp/falsify-sharded|DIR|g" "$tmp/falsify-sharded/$f"); then
    fail "$f: the search sharded by Slurm differs from the unsharded one"
  fi
done
note "PASS: falsify.jsonl, iterations.jsonl and modes.json of the search sharded by Slurm are" \
     "byte-identical to the unsharded search's"
