#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# The flow-curve workflow's CI-size study (examples/flowcurve/config/ci.yaml), run twice:
# on this machine (examples/flowcurve/make_study.sh ci, snakemake -j 2), then through a
# real Slurm through the repository's profile (examples/workflow/slurm: every point is an
# sbatch job). Checks: the local run resumes (a second invocation reruns nothing), every
# point of the Slurm run ran inside a Slurm job, and both CSVs agree (all columns except
# core_hours_per_strain, which is the wall time).
#
# The Slurm is a single-node one started here from a temporary folder with its own config
# (Debian's slurm-wlm and munge: munged, slurmctld, slurmd on this host with its CPUs, no
# accounting) and stopped at the end by the PIDs it started. Where it cannot be started
# the test prints SKIPPED and exits 77 (ctest: "Skipped"); under CI (CI=true) that is a
# failure instead, since CI installs Slurm (scripts/install-deps.sh) and must run it.
#
#   tests/workflow/slurm_study.sh --lmp build/lmp --plugin build/lubricateclmplugin.so \
#                                 [--tool build/lubeclm-model] [--keep DIR]
set -uo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
lmp=$repo/build/lmp
plugin=$repo/build/lubricateclmplugin.so
tool=$repo/build/lubeclm-model
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --lmp) lmp=$2; shift 2 ;;
    --plugin) plugin=$2; shift 2 ;;
    --tool) tool=$2; shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
t_start=$SECONDS

fail() { echo "FAILED: $*"; exit 1; }
skip() {
  if [ "${CI:-}" = "true" ] && [ "${LUBECLM_ALLOW_SLURM_SKIP:-0}" != "1" ]; then
    echo "FAILED (CI must run Slurm): $*"; exit 1
  fi
  echo "SKIPPED: $* -- the Slurm workflow test did NOT run"; exit 77
}
phase() { echo "=== $1 ($((SECONDS - t_start)) s)"; }

command -v snakemake >/dev/null || skip "snakemake is not installed (scripts/install-deps.sh)"
for f in "$lmp" "$plugin"; do [ -e "$f" ] || fail "$f not found"; done

work=${keep:-$(mktemp -d /tmp/lubeclm-slurm-test.XXXXXX)}
mkdir -p "$work"
S=$work/slurm    # the Slurm's own folder: config, state, spool, logs, pid files, munge
mkdir -p "$S/state" "$S/spool" "$S/munge"
started_pids=()
cancel_jobs() {    # jobs of this Slurm only (SLURM_CONF), before its daemons stop
  [ -n "${SLURM_CONF:-}" ] && [ -e "$SLURM_CONF" ] || return 0
  scancel --full --quiet -u root 2>/dev/null || true
  for _ in $(seq 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
}
stop_daemons() {
  # stop what this test started, by PID, in reverse order (slurmd, slurmctld, munged)
  local i pid
  cancel_jobs
  for ((i = ${#started_pids[@]} - 1; i >= 0; i--)); do
    pid=${started_pids[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -0 "$pid" 2>/dev/null && { echo "PID $pid still running: KILL"; kill -KILL "$pid" 2>/dev/null; }
  done
  started_pids=()
  [ -n "$keep" ] || rm -rf "$work"
}
trap stop_daemons EXIT
trap 'exit 130' INT TERM
# A watchdog in a session of its own: if this script dies without running its EXIT trap
# (SIGKILL, e.g. at ctest's timeout), it cancels the jobs and stops the daemons of $S, by
# the PIDs of their pid files (only processes whose command line names $S).
setsid bash -c '
  parent=$1 S=$2
  while kill -0 "$parent" 2>/dev/null; do sleep 2; done
  [ -e "$S/slurm.conf" ] || exit 0
  export SLURM_CONF=$S/slurm.conf PATH=$PATH:/usr/sbin
  scancel --full --quiet -u root 2>/dev/null; sleep 3
  for f in slurmd.pid slurmctld.pid munge/munged.pid; do
    pid=$(cat "$S/$f" 2>/dev/null) || continue
    tr "\0" " " < "/proc/$pid/cmdline" 2>/dev/null | grep -qF "$S" && kill -TERM "$pid"
    sleep 1
  done' watchdog $$ "$S" > /dev/null 2>&1 < /dev/null &

# ---------------------------------------------------------------- local run, resume
phase "local run: make_study.sh ci"
local_dir=$work/local
mkdir -p "$local_dir"
cfg=(--config "lmp=$lmp" "plugin=$plugin" "tool=$tool")
"$repo/examples/flowcurve/make_study.sh" ci --directory "$local_dir" "${cfg[@]}" \
  > "$work/local.log" 2>&1 || { cat "$work/local.log"; fail "local CI study"; }
grep -E '^\[ *[0-9]+/[0-9]+\]' "$work/local.log" | head -3
npoints=$(ls "$local_dir"/runs_ci/*/done.json | wc -l)
[ "$npoints" -ge 4 ] || fail "only $npoints points finished"
[ -s "$local_dir/results_ci.csv" ] || fail "no CSV"
for f in results_ci.provenance.txt figures_ci/flow_curves.png figures_ci/viscosity_vs_phi.png \
         figures_ci/contact_normal_tangential.png figures_ci/microstructure_vs_rate.png \
         figures_ci/microstructure_vs_phi.png figures_ci/stress_vs_time.png; do
  [ -s "$local_dir/$f" ] || fail "$f missing"
done
grep -q "plugin version: 0.1.0" "$local_dir/results_ci.provenance.txt" || fail "provenance: no plugin version"
grep -q "LAMMPS version: [0-9]" "$local_dir/results_ci.provenance.txt" || fail "provenance: no LAMMPS version"
phase "local run again: nothing may rerun"
stamps_before=$(stat -c '%n %Y' "$local_dir"/runs_ci/*/done.json)
"$repo/examples/flowcurve/make_study.sh" ci --directory "$local_dir" "${cfg[@]}" \
  > "$work/local2.log" 2>&1 || { cat "$work/local2.log"; fail "second local invocation"; }
grep -q "Nothing to be done" "$work/local2.log" || { cat "$work/local2.log"; fail "the second invocation ran jobs"; }
[ "$(stat -c '%n %Y' "$local_dir"/runs_ci/*/done.json)" = "$stamps_before" ] || fail "finished points were rerun"

# ---------------------------------------------------------------- a single-node Slurm
phase "starting munged, slurmctld, slurmd in $S"
for b in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$b" >/dev/null || [ -x "/usr/sbin/$b" ] || skip "$b not found (Debian's slurm-wlm and munge)"
done
PATH=$PATH:/usr/sbin
free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
host=$(hostname)
ctld_port=$(free_port); slurmd_port=$(free_port)
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((ctld_port + 1))
mem_mb=$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)
dd if=/dev/urandom of="$S/munge/munge.key" bs=1024 count=1 status=none
chmod 700 "$S/munge"; chmod 400 "$S/munge/munge.key"
munged --force --key-file="$S/munge/munge.key" --socket="$S/munge/munge.sock" \
  --pid-file="$S/munge/munged.pid" --log-file="$S/munge/munged.log" \
  --seed-file="$S/munge/munge.seed" > "$S/munged.out" 2>&1 || skip "munged does not start: $(cat "$S/munged.out")"
for _ in $(seq 50); do [ -s "$S/munge/munged.pid" ] && break; sleep 0.1; done
[ -s "$S/munge/munged.pid" ] || skip "munged wrote no pid file"
started_pids+=("$(cat "$S/munge/munged.pid")")
cat > "$S/slurm.conf" <<EOF
ClusterName=lubeclmtest
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$S/munge/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/slurmctld.log
SlurmdLogFile=$S/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerParameters=sched_interval=2
NodeName=$host CPUs=$(nproc) RealMemory=$mem_mb State=UNKNOWN
PartitionName=compute Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$S/slurm.conf
slurmctld -f "$S/slurm.conf" > "$S/slurmctld.out" 2>&1 || skip "slurmctld does not start: $(cat "$S/slurmctld.out")"
for _ in $(seq 50); do [ -s "$S/slurmctld.pid" ] && break; sleep 0.1; done
[ -s "$S/slurmctld.pid" ] || skip "slurmctld wrote no pid file: $(tail -5 "$S/slurmctld.log" 2>/dev/null)"
started_pids+=("$(cat "$S/slurmctld.pid")")
slurmd -f "$S/slurm.conf" > "$S/slurmd.out" 2>&1 || skip "slurmd does not start: $(cat "$S/slurmd.out")"
for _ in $(seq 50); do [ -s "$S/slurmd.pid" ] && break; sleep 0.1; done
[ -s "$S/slurmd.pid" ] || skip "slurmd wrote no pid file: $(tail -5 "$S/slurmd.log" 2>/dev/null)"
started_pids+=("$(cat "$S/slurmd.pid")")
idle=""
for _ in $(seq 60); do
  sinfo -h -N -o '%t' 2>/dev/null | grep -qE '^(idle|mix)' && { idle=yes; break; }
  sleep 0.5
done
[ -n "$idle" ] || skip "the Slurm node did not become idle: $(sinfo -N 2>&1 | tail -2); $(tail -3 "$S/slurmd.log")"
sinfo
phase "Slurm up (daemon PIDs ${started_pids[*]})"

# ---------------------------------------------------------------- the study through Slurm
slurm_dir=$work/slurm_run
mkdir -p "$slurm_dir"
"$repo/examples/flowcurve/make_study.sh" ci --directory "$slurm_dir" "${cfg[@]}" \
  --profile "$repo/examples/workflow/slurm" --max-status-checks-per-second 5 \
  > "$work/slurm.log" 2>&1 || { tail -40 "$work/slurm.log"; tail -20 "$S/slurmctld.log"; fail "Slurm CI study"; }
phase "Slurm run done"
nsub=$(grep -c "with external jobid" "$work/slurm.log")
nlogs=$(ls "$slurm_dir"/slurm_logs/*.out 2>/dev/null | wc -l)
echo "sbatch submissions: $nsub, Slurm job logs: $nlogs, points: $npoints"
[ "$nsub" -eq "$npoints" ] && [ "$nlogs" -eq "$npoints" ] || { cat "$work/slurm.log"; fail "not every point went through sbatch"; }
/usr/bin/python3 - "$local_dir" "$slurm_dir" <<'EOF' || fail "the CSVs differ"
import csv, glob, json, os, sys
local, slurm = sys.argv[1:]
for d in glob.glob(os.path.join(slurm, "runs_ci", "*", "done.json")):
    job = json.load(open(d)).get("slurm_job")
    assert job, f"{d}: not run inside a Slurm job"
rows = [list(csv.DictReader(open(os.path.join(x, "results_ci.csv")))) for x in (local, slurm)]
assert rows[0] and len(rows[0]) == len(rows[1]), [len(r) for r in rows]
assert list(rows[0][0]) == list(rows[1][0]), "columns differ"
for a, b in zip(*rows):
    for k in a:
        if k != "core_hours_per_strain" and a[k] != b[k]:
            sys.exit(f"{a['regime']} phi {a['phi']} rate {a['gdot_over_gdot0']}: {k} {a[k]} != {b[k]}")
print(f"CSV of the Slurm run == CSV of the local run ({len(rows[0])} rows, "
      f"{len(rows[0][0]) - 1} columns compared)")
EOF

# ---------------------------------------------------------------- the large-run job script
phase "examples/large/job.slurm through sbatch (2 ranks, N = 2000, 100 steps)"
large=$work/large
mkdir -p "$large"
# the packing on one rank here (2 ranks of 1000 spheres on a busy 2-core machine spend
# their 6000 packing steps waiting for each other), the sheared run through the job script
OMP_NUM_THREADS=1 nice -n 10 "$lmp" -in "$repo/examples/large/in.large" -var N 2000 \
  -var save "$large/pack.data" -var plugin "$plugin" -var packing "$repo/examples/shear/in.packing" \
  -log "$large/log.pack" -screen none || fail "in.large: packing"
sbatch --wait --parsable -N 1 -n 2 --ntasks-per-node=2 -c 1 -t 10 -p compute -D "$large" \
  -o "$large/large.%j.out" \
  --export="ALL,REPO=$repo,LMP=$lmp,PLUGIN=$plugin,DATA=$large/pack.data,STEPS=100" \
  "$repo/examples/large/job.slurm" > "$large/sbatch.out" 2>&1 \
  || { cat "$large/sbatch.out" "$large"/large.*.out; fail "job.slurm"; }
grep -q "Loop time of .* on 2 procs for 100 steps with 2000 atoms" "$large"/log.large.* \
  || { cat "$large"/large.*.out; tail -20 "$large"/log.large.*; fail "job.slurm: no 2-rank run"; }
echo "job.slurm: $(grep -h '^Loop time' "$large"/log.large.* | tail -1)"
phase "all checks passed"
echo "1 passed, 0 failed"
