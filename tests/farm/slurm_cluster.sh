# A private one-node Slurm cluster for the farm tests (docs/farm.md, "Testing").
# Sourced by the tests: `slurm_cluster_start DIR` brings up munged, slurmctld
# and slurmd with their configuration, sockets, ports, pid files, spool and
# logs all inside DIR, so a cluster the machine already runs is left alone;
# `slurm_cluster_stop` stops exactly the daemons it started, by their pid files.
# Needs root (slurmd) and the Debian packages slurm-wlm and munge.

# Exit code CTest reads as "skipped" (SKIP_RETURN_CODE).
readonly slurm_skip=77

# Skips (outside CI) or fails (under CI) when the cluster cannot be had here.
slurm_cluster_require() {
  local missing=""
  for program in munged slurmctld slurmd sbatch squeue sinfo scancel; do
    command -v "$program" >/dev/null 2>&1 || missing+=" $program"
  done
  [[ -r /etc/munge/munge.key ]] || missing+=" /etc/munge/munge.key"
  [[ $(id -u) -eq 0 ]] || missing+=" root"
  if [[ -n $missing ]]; then
    if [[ -n ${CI:-} ]]; then
      echo "FAIL: the Slurm test cluster needs$missing (scripts/install-deps.sh --with-test-data installs slurm-wlm and munge)" >&2
      exit 1
    fi
    echo "skipped: the Slurm test cluster needs$missing" >&2
    exit $slurm_skip
  fi
}

# A TCP port nobody listens on now.
slurm_free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])'
}

slurm_cluster_start() {
  slurm_dir=$1
  local host cpus memory
  host=$(hostname -s)
  cpus=$(nproc)
  memory=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))  # never more than the machine has
  mkdir -p "$slurm_dir/spool/slurmd" "$slurm_dir/spool/slurmctld" "$slurm_dir/log"
  chmod 700 "$slurm_dir"
  cat > "$slurm_dir/slurm.conf" <<CONF
ClusterName=camanimtest
SlurmctldHost=$host
SlurmctldPort=$(slurm_free_port)
SlurmdPort=$(slurm_free_port)
AuthType=auth/munge
AuthInfo=socket=$slurm_dir/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SlurmctldPidFile=$slurm_dir/slurmctld.pid
SlurmdPidFile=$slurm_dir/slurmd.pid
SlurmdSpoolDir=$slurm_dir/spool/slurmd
StateSaveLocation=$slurm_dir/spool/slurmctld
SlurmUser=root
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldLogFile=$slurm_dir/log/slurmctld.log
SlurmdLogFile=$slurm_dir/log/slurmd.log
KillWait=5
MinJobAge=2
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=main Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$slurm_dir/slurm.conf
  munged --force --socket="$slurm_dir/munge.socket" --pid-file="$slurm_dir/munged.pid" \
    --log-file="$slurm_dir/log/munged.log" --seed-file="$slurm_dir/munged.seed"
  slurmctld -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF"
  local tries=0
  until sinfo -h -o '%t' 2>/dev/null | grep -qE '^(idle|mix|alloc)'; do
    tries=$((tries + 1))
    if ((tries > 120)); then
      echo "FAIL: the test cluster did not come up; logs in $slurm_dir/log" >&2
      sinfo >&2 || true
      tail -5 "$slurm_dir"/log/*.log >&2 || true
      return 1
    fi
    sleep 0.5
  done
}

# Stops what slurm_cluster_start started, by pid file, and waits for each to end.
slurm_cluster_stop() {
  [[ -n ${slurm_dir:-} ]] || return 0
  local name pid
  for name in slurmd slurmctld munged; do
    [[ -f $slurm_dir/$name.pid ]] || continue
    pid=$(cat "$slurm_dir/$name.pid")
    [[ $pid =~ ^[0-9]+$ ]] || continue
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 1 100); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    if kill -0 "$pid" 2>/dev/null; then
      echo "FAIL: $name (pid $pid) did not stop" >&2
      return 1
    fi
  done
  slurm_dir=""
}

# Waits until job $1 has left the queue (at most $2 seconds).
slurm_wait_job() {
  local job=$1 limit=$2 waited=0
  while [[ -n $(squeue -h -j "$job" 2>/dev/null) ]]; do
    waited=$((waited + 1))
    if ((waited > limit * 2)); then
      echo "FAIL: job $job still queued after $limit s" >&2
      squeue >&2
      return 1
    fi
    sleep 0.5
  done
}
