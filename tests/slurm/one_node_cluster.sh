#!/usr/bin/env bash
# Starts a one-node Slurm cluster from Debian's packages in a scratch folder (its own munged, a
# private slurm.conf that SLURM_CONF points every Slurm command at; nothing under /etc is touched)
# and stops every daemon it started, by the pid it recorded. Sourced by the slurm tests:
#   source tests/slurm/one_node_cluster.sh; StartCluster DIR; ...; StopCluster (also on EXIT)
# Ports: 16817 (slurmctld), 16818 (slurmd), or SLURM_TEST_PORT and the next one.

StartCluster() {
  cluster_dir="$1"
  mkdir -p "${cluster_dir}"/{state,spool,log,munge}
  local host cpus port
  host="$(hostname -s)"
  cpus="$(nproc)"
  port="${SLURM_TEST_PORT:-16817}"
  for command in munged munge slurmctld slurmd sinfo sbatch; do
    if ! command -v "${command}" > /dev/null && [[ ! -x "/usr/sbin/${command}" ]]; then
      echo "one_node_cluster: ${command} is missing (scripts/setup.sh installs slurmctld, slurmd, slurm-client, munge)" >&2
      return 2
    fi
  done
  # munged of our own: private socket, pid and log in the scratch folder, the package's key
  chown munge:munge "${cluster_dir}/munge" 2> /dev/null || true
  chmod 0700 "${cluster_dir}/munge"
  /usr/sbin/munged --force --socket="${cluster_dir}/munge/munge.socket" --pid-file="${cluster_dir}/munge/munged.pid" \
    --log-file="${cluster_dir}/log/munged.log" --seed-file="${cluster_dir}/munge/munged.seed" \
    --key-file=/etc/munge/munge.key
  for _ in $(seq 50); do [[ -S "${cluster_dir}/munge/munge.socket" ]] && break; sleep 0.1; done
  munge --socket="${cluster_dir}/munge/munge.socket" -n | unmunge --socket="${cluster_dir}/munge/munge.socket" > /dev/null
  cat > "${cluster_dir}/slurm.conf" <<CONF
ClusterName=tgrsim
SlurmctldHost=${host}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=${cluster_dir}/munge/munge.socket
StateSaveLocation=${cluster_dir}/state
SlurmdSpoolDir=${cluster_dir}/spool
SlurmctldPidFile=${cluster_dir}/slurmctld.pid
SlurmdPidFile=${cluster_dir}/slurmd.pid
SlurmctldLogFile=${cluster_dir}/log/slurmctld.log
SlurmdLogFile=${cluster_dir}/log/slurmd.log
SlurmctldPort=${port}
SlurmdPort=$((port + 1))
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerParameters=defer_batch=0
MinJobAge=600
NodeName=${host} CPUs=${cpus} RealMemory=2000 State=UNKNOWN
PartitionName=debug Nodes=${host} Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="${cluster_dir}/slurm.conf"
  /usr/sbin/slurmctld -c
  /usr/sbin/slurmd
  for _ in $(seq 100); do
    if sinfo -h -o '%t' 2> /dev/null | grep -q idle; then
      echo "one_node_cluster: up (${host}, ${cpus} CPUs, ${cluster_dir})"
      return 0
    fi
    sleep 0.2
  done
  echo "one_node_cluster: the node did not come up; logs in ${cluster_dir}/log" >&2
  tail -5 "${cluster_dir}/log/"*.log >&2 || true
  return 1
}

StopCluster() {
  [[ -n "${cluster_dir:-}" ]] || return 0
  local pidfile pid
  for pidfile in "${cluster_dir}/slurmd.pid" "${cluster_dir}/slurmctld.pid" "${cluster_dir}/munge/munged.pid"; do
    [[ -f "${pidfile}" ]] || continue
    pid="$(cat "${pidfile}")"
    kill "${pid}" 2> /dev/null || true
    for _ in $(seq 50); do kill -0 "${pid}" 2> /dev/null || break; sleep 0.1; done
    kill -9 "${pid}" 2> /dev/null || true
    rm -f "${pidfile}"
  done
  cluster_dir=""
}
