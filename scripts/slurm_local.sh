#!/usr/bin/env bash
# A single-node SLURM cluster on this machine, from Debian's packages (slurmctld, slurmd,
# slurm-client, munge), configured in a folder of its own and reachable on loopback only:
#
#   scripts/slurm_local.sh start DIR    starts munged, slurmctld and slurmd with DIR/slurm.conf;
#                                       prints the line to source (export SLURM_CONF=...)
#   scripts/slurm_local.sh stop DIR     stops them
#
# Nothing outside DIR is written or read (no /etc/slurm, no /etc/munge). `start` waits until
# the node is idle and exits 1 with the daemons' logs when it cannot get there (e.g. no root
# where munged or slurmd need it).
set -euo pipefail
cmd=${1:-} dir=${2:-}
[[ ($cmd == start || $cmd == stop) && -n $dir ]] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
mkdir -p "$dir"
dir=$(cd "$dir" && pwd -P)

stop() {
  for p in slurmd slurmctld munged; do
    [[ -f $dir/$p.pid ]] && kill "$(cat "$dir/$p.pid")" 2>/dev/null || true
  done
  sleep 1
  for p in slurmd slurmctld munged; do
    [[ -f $dir/$p.pid ]] && kill -9 "$(cat "$dir/$p.pid")" 2>/dev/null || true
    rm -f "$dir/$p.pid"
  done
}
if [[ $cmd == stop ]]; then stop; exit 0; fi

for p in munged mungekey slurmctld slurmd sbatch sinfo; do
  command -v "$p" >/dev/null || { echo "$0: $p not found (apt-get install slurmctld slurmd slurm-client munge)" >&2; exit 1; }
done
node=$(hostname -s)
# Ports free on loopback (the cluster's own, not SLURM's default 6817/6818).
port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
ctld_port=$(port) d_port=$(port)
mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
chmod 700 "$dir/munge"
[[ -f $dir/munge/munge.key ]] || mungekey -c -k "$dir/munge/munge.key" -b 1024
chmod 600 "$dir/munge/munge.key"
cat > "$dir/slurm.conf" <<CONF
ClusterName=hexafly-local
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" \
  --log-file="$dir/munged.log" --seed-file="$dir/munge/munge.seed" --force
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF" -i
slurmd -f "$SLURM_CONF" -N "$node"
for _ in $(seq 1 60); do
  if sinfo -h -o %T 2>/dev/null | grep -q idle; then
    echo "export SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 1
done
echo "$0: the node did not become idle in 60 s; the daemons' logs:" >&2
tail -n 20 "$dir"/*.log >&2 || true
stop
exit 1
