#!/usr/bin/env bash
# A one-node SLURM cluster on localhost, for testing the SLURM profile (not for production).
#   profiles/slurm/local_cluster.sh install   # Debian's slurm-wlm and munge (as root)
#   profiles/slurm/local_cluster.sh start     # munged, slurmctld and slurmd; waits until idle
#   profiles/slurm/local_cluster.sh stop      # stops them and removes the slurm.conf it wrote
# No slurmdbd: the executor plugin asks squeue for job states (profiles/slurm/config.yaml),
# and MinJobAge keeps finished jobs visible to it. A slurm.conf left behind would cost every later
# snakemake start ~9 s: the SLURM executor plugin runs `scontrol show config` when it is imported,
# which waits for the stopped controller; without a slurm.conf it fails at once.
set -euo pipefail
CONF=/etc/slurm/slurm.conf
CLUSTER=spamtest
CPUS=$(nproc)
MEM=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 8 / 10))

install() {
    command -v slurmctld >/dev/null && command -v munged >/dev/null && return
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
}

ours() {
    grep -qx "ClusterName=$CLUSTER" "$CONF" 2>/dev/null
}

configure() {
    if [ -e "$CONF" ] && ! ours; then
        echo "$CONF exists and is not this test cluster's (ClusterName=$CLUSTER): not overwriting it" >&2
        exit 1
    fi
    mkdir -p /etc/slurm /var/spool/slurmctld /var/spool/slurmd /var/log/slurm /run/munge
    cat >"$CONF" <<CONF
ClusterName=$CLUSTER
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
MinJobAge=3600
NodeName=localhost CPUs=$CPUS RealMemory=$MEM State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
    if [ ! -s /etc/munge/munge.key ]; then
        dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null
    fi
    chown -R munge:munge /etc/munge /run/munge /var/lib/munge /var/log/munge 2>/dev/null || true
    chmod 0400 /etc/munge/munge.key
}

start() {
    install
    configure
    pgrep -x munged >/dev/null || su -s /bin/sh munge -c /usr/sbin/munged
    pgrep -x slurmctld >/dev/null || slurmctld
    pgrep -x slurmd >/dev/null || slurmd -N localhost
    for _ in $(seq 60); do
        state=$(sinfo -h -n localhost -o %T 2>/dev/null || true)
        if [ "$state" = idle ]; then
            echo "local SLURM cluster up: $(sinfo -h -o '%P %D %c %m %T')"
            return
        fi
        sleep 1
    done
    echo "local SLURM cluster did not come up (node state: ${state:-none})" >&2
    tail -n 20 /var/log/slurm/slurmctld.log /var/log/slurm/slurmd.log >&2 || true
    exit 1
}

stop() {
    pkill -x slurmd || true
    pkill -x slurmctld || true
    pkill -x munged || true
    if ours; then rm -f "$CONF"; fi
}

"${1:?usage: $0 install|start|stop}"
