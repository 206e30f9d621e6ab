#!/bin/bash
# `snell farm slurm` on a real one-node Slurm started here on localhost (munged, slurmctld,
# slurmd from Debian's munge and slurm-wlm, all state in a temporary folder, stopped by their
# pid files at exit). A 12-frame, 4-tile animation goes through sbatch (a 48-task job array and
# a merge job with --dependency=afterok); the merged frames must be byte-identical to a local
# `snell render`. One task is killed while it runs and requeued (`scontrol requeue`, what Slurm
# does after a node failure); a finished task requeued again finds its piece complete and skips
# it; the result stays byte-identical. Then a task is cancelled with scancel and requeued, the
# rest of a resubmitted array skipping their pieces, and the merge is again byte-identical.
# usage: slurm_farm_test.sh SNELL TEST_DATA_DIR
set -euo pipefail
SNELL=$1
DATA=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$(id -u)" = 0 ] || fail "needs root (SlurmUser=root, as on CI)"
for tool in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
    command -v $tool >/dev/null || fail "$tool missing: scripts/install-deps installs munge and slurm-wlm"
done

T=$(mktemp -d /tmp/snell-slurm.XXXXXX)
stop() {
    for pid in "$T/slurmd.pid" "$T/slurmctld.pid" "$T/munge/munged.pid"; do
        [ -f "$pid" ] && kill "$(cat "$pid")" 2>/dev/null || true
    done
    sleep 0.5
    if [ "${KEEP:-0}" = 1 ]; then echo "kept $T"; else rm -rf "$T"; fi
}
trap stop EXIT

# ---- a one-node Slurm on localhost
mkdir -p "$T/state" "$T/spool" "$T/munge"
chmod 700 "$T/munge"
head -c 1024 /dev/urandom > "$T/munge/munge.key"
chmod 600 "$T/munge/munge.key"
munged --force --socket="$T/munge/munge.sock" --key-file="$T/munge/munge.key" \
    --pid-file="$T/munge/munged.pid" --log-file="$T/munge/munged.log" \
    --seed-file="$T/munge/munge.seed"
port=$((20000 + RANDOM % 20000))
cat > "$T/slurm.conf" <<EOF
ClusterName=snelltest
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MinJobAge=600
# Slurm starts a few jobs every 3 s; 12 slots (on 2 cores, config_overrides: trust this line)
# keep the 48 tiny tasks from waiting in line.
SlurmdParameters=config_overrides
SchedulerParameters=batch_sched_delay=0
NodeName=localhost NodeAddr=127.0.0.1 CPUs=12 State=UNKNOWN
PartitionName=snell Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$T/slurm.conf
slurmctld -i -f "$T/slurm.conf"
slurmd -f "$T/slurm.conf" -N localhost
for i in $(seq 100); do
    sinfo -h -o %T 2>/dev/null | grep -q idle && break
    [ $i = 100 ] && { tail "$T/slurmctld.log" "$T/slurmd.log"; fail "slurm did not come up"; }
    sleep 0.2
done

# ---- the animation: 12 frames of 96x64 (6 blocks of 32x32, so 4 tiles are uneven), AA on
cat > "$T/anim.ini" <<EOF
Input_File_Name=$DATA/anim.pov
Width=96
Height=64
Antialias=on
Antialias_Threshold=0.1
Initial_Frame=1
Final_Frame=12
EOF
"$SNELL" render --ini "$T/anim.ini" -o "$T/local/" --threads 2 --no-progress -q >/dev/null
[ "$(ls "$T/local" | wc -l)" = 12 ] || fail "the local render wrote $(ls "$T/local")"

# ---- bad farm input: usage errors, nothing written
for bad in "--frames 5-2 --tiles 4" "--frames 1-12 --tiles 0" "--frames x --tiles 2"; do
    set +e
    "$SNELL" farm slurm "$T/anim.ini" $bad -o "$T/bad" 2>"$T/bad.err"
    rc=$?
    set -e
    [ $rc = 2 ] || fail "farm $bad exited $rc, expected 2: $(cat "$T/bad.err")"
    [ ! -e "$T/bad/render.sbatch" ] || fail "farm $bad wrote scripts"
done

"$SNELL" farm slurm "$T/anim.ini" --frames 1-12 --tiles 4 -o "$T/farm" -- -q
grep -q -- "--array=0-47" "$T/farm/render.sbatch" || fail "no 48-task array: $(cat "$T/farm/render.sbatch")"
read -r array merge < <(bash "$T/farm/submit.sh")
echo "array job $array, merge job $merge"
scontrol show job "$merge" | grep -q "Dependency=afterok:$array" || fail "merge does not wait for the array"

state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1; }
wait_for() {  # JOB STATE SECONDS
    for i in $(seq $(($3 * 5))); do
        [ "$(state "$1")" = "$2" ] && return 0
        sleep 0.2
    done
    fail "job $1 is $(state "$1"), not $2, after $3 s"
}

# Requeues a task. Slurm delays a requeued job by two minutes, so that slurmd has let go of the
# killed run (a relaunch before that fails: "already killed, do not launch"); a few seconds do.
requeue() {
    scontrol requeue "$1"
    for i in $(seq 50); do
        [ "$(state "$1")" = PENDING ] && break
        sleep 0.2
    done
    sleep 4
    scontrol update jobid="$1" StartTime=now
}

# Kill a task while it runs and requeue it: the first task seen running (48 tasks for 12
# slots, so one is); if none is caught running, task 10, finished by then, is requeued instead.
victim=""
for i in $(seq 300); do
    victim=$(squeue -h -t R -r -j "$array" -o %i 2>/dev/null | grep "_" | head -1 || true)
    [ -n "$victim" ] && break
    sleep 0.05
done
[ -n "$victim" ] || victim="${array}_10"
index=${victim#*_}
echo "task $index was $(state "$victim") when requeued"
requeue "$victim"
wait_for "$merge" COMPLETED 180
restarts=$(scontrol show job "$victim" | sed -n 's/.*Restarts=\([0-9]*\).*/\1/p')
[ "$restarts" -ge 1 ] || fail "task 10 was not requeued (Restarts=$restarts)"
for f in $(seq -w 1 12); do
    cmp "$T/local/anim$f.png" "$T/farm/anim$f.png" || fail "frame $f differs from the local render"
done
ls "$T/farm/pieces" | grep -v '\.piece$' && fail "temporary files left in pieces/"
echo "12 merged frames byte-identical to the local render"

# A finished task requeued again finds its piece complete and valid, and skips it.
piece="$T/farm/pieces/anim$(printf %02d $((1 + index / 4))).png.tile-$((index % 4 + 1))-of-4.piece"
before=$(md5sum < "$piece")
requeue "$victim"
wait_for "$victim" COMPLETED 60
log="$T/farm/logs/render-${array}_$index.log"
grep -q "is complete, skipped" "$log" || fail "the requeued task did not skip its piece: $(cat "$log")"
[ "$(md5sum < "$piece")" = "$before" ] || fail "the skipped piece changed"
"$SNELL" merge "$T/farm/pieces" -o "$T/again" --frames 1-12
for f in $(seq -w 1 12); do
    cmp "$T/local/anim$f.png" "$T/again/anim$f.png" || fail "frame $f differs after the requeues"
done

# scancel, then requeue: resubmit the array with one piece gone; every other task finds its
# piece and skips it. The task is held before it starts (holding it gives it a job record of its
# own, which a cancelled array task needs to be requeued), cancelled with scancel, requeued and
# run. Slurm 22.05 then counts the array's afterok as failed for good (the merge job ends up
# DependencyNeverSatisfied), so the merge is submitted again after the task, as docs/scale.md
# says; the frames must still be byte-identical.
gone="$T/farm/pieces/anim05.png.tile-2-of-4.piece"  # task 17: frame 5, tile 2
rm "$gone"
array2=$(sbatch --parsable --hold "$T/farm/render.sbatch")
array2=${array2%%;*}
merge2=$(sbatch --parsable --dependency=afterok:$array2 "$T/farm/merge.sbatch")
merge2=${merge2%%;*}
scontrol hold "${array2}_17"
scancel "${array2}_17"
wait_for "${array2}_17" CANCELLED 30
requeue "${array2}_17"
scontrol release "$array2"  # the array, 17 with it (a requeued job keeps its hold)
wait_for "${array2}_17" COMPLETED 60
[ -f "$gone" ] || fail "the requeued task 17 did not write its piece"
for i in $(seq 150); do
    [ -z "$(squeue -h -r -j "$array2" 2>/dev/null)" ] && break
    sleep 0.2
done
sleep 2
reason=$(scontrol show job "$merge2" | sed -n 's/.*Reason=\([A-Za-z]*\).*/\1/p')
echo "the merge job after scancel + requeue: $(state "$merge2") ($reason)"
scancel "$merge2" 2>/dev/null || true
rm -f "$T"/farm/anim*.png
merge3=$(sbatch --parsable --dependency=afterok:${array2}_17 "$T/farm/merge.sbatch")
wait_for "${merge3%%;*}" COMPLETED 60
for f in $(seq -w 1 12); do
    cmp "$T/local/anim$f.png" "$T/farm/anim$f.png" || fail "frame $f differs after scancel + requeue"
done
grep -L "is complete, skipped" "$T"/farm/logs/render-${array2}_*.log | grep -qv "_17.log" &&
    fail "tasks of the resubmitted array rendered pieces that were there"
echo "PASS"
