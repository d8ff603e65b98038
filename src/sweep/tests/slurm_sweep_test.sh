#!/usr/bin/env bash
# CTest `slurm_sweep` (label slurm; docs/sweeps.md): the Slurm backend of `ontogeny sweep` on a
# real one-node cluster started here (scripts/slurm-cluster), against the local backend.
#
#   slurm_sweep_test.sh ONTOGENY SLURM_CLUSTER
#
# 1. The same short handeye sweep on both backends gives identical per-run summaries (wall-clock
#    keys aside) and the same sweep.csv and summary.csv (their wall-clock columns and rows aside).
# 2. sbatch refusing the array (an unknown partition) is exit 1 with sbatch's own message.
# 3. A Slurm sweep stopped (Ctrl-C) after its first complete run, its array cancelled, and run
#    again ends with every run complete; the runs complete before are kept, not run again (their
#    summaries, wall-clock included, are unchanged byte for byte).
# The daemons are stopped by their pids on every exit. Exit 77 (skip) when the cluster cannot be
# had: Slurm or munge not installed, or a daemon that does not come up.
set -euo pipefail
ontogeny=$1
cluster=$2

tmp=$(mktemp -d "${TMPDIR:-/tmp}/ontogeny-slurm-test.XXXXXX")
sweep_pid=""
cleanup() {
  [ -n "$sweep_pid" ] && kill -KILL "$sweep_pid" 2>/dev/null
  "$cluster" stop "$tmp/cluster" || true
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

fail() {
  echo "slurm_sweep: FAILED: $*" >&2
  exit 1
}
now() { date +%s.%N; }
seconds_since() { python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$1" "$(now)"; }

# The cluster; "skipped" and the reason when it cannot be had.
t0=$(now)
rc=0
"$cluster" start "$tmp/cluster" || rc=$?
if ((rc == 77)); then
  echo "slurm_sweep: skipped: no one-node Slurm cluster on this machine (reason above)"
  exit 77
fi
((rc == 0)) || fail "scripts/slurm-cluster start exited $rc"
echo "slurm_sweep: node idle $(seconds_since "$t0") s after start"
export SLURM_CONF=$tmp/cluster/slurm.conf

# A short handeye run (a few seconds): one arm, few movements and babbling saccades.
short=(--set handeye.arms=left --set handeye.movements=80 --set handeye.test_every=40
  --set vm.babble_movements=200 --set vm.refinements=80)
# Each sweep is bounded well inside CTest's timeout, so that a hung one still ends in the trap
# that stops the daemons (CTest's own kill would miss them: they are no children of this script).
sweep() { timeout 120 "$ontogeny" sweep handeye "${short[@]}" "$@"; }

# 1. Both backends, the same four runs.
t0=$(now)
sweep --seeds 1-4 --backend slurm --out "$tmp/slurm" >"$tmp/slurm.out" 2>&1 ||
  fail "slurm sweep exited $?: $(cat "$tmp/slurm.out")"
echo "slurm_sweep: slurm backend, 4 runs: $(seconds_since "$t0") s"
grep -q "4 runs; 4 run now, 0 already complete, 0 failed" "$tmp/slurm.out" ||
  fail "slurm sweep output: $(cat "$tmp/slurm.out")"
t0=$(now)
sweep --seeds 1-4 --backend local --workers 2 --out "$tmp/local" >"$tmp/local.out" 2>&1 ||
  fail "local sweep exited $?: $(cat "$tmp/local.out")"
echo "slurm_sweep: local backend, 4 runs, 2 workers: $(seconds_since "$t0") s"
python3 - "$tmp/slurm" "$tmp/local" <<'EOF' || fail "the backends disagree (above)"
import csv, json, pathlib, sys
slurm, local = map(pathlib.Path, sys.argv[1:])
wall = {"wall_seconds", "real_time_factor"}
def summaries(d):
    return {p.parent.name: json.loads(p.read_text()) for p in sorted(d.glob("runs/*/summary.json"))}
a, b = summaries(slurm), summaries(local)
assert sorted(a) == ["c0-seed1", "c0-seed2", "c0-seed3", "c0-seed4"], sorted(a)
assert sorted(a) == sorted(b), (sorted(a), sorted(b))
for name in a:
    assert a[name]["complete"] is True, name
    for k in wall:
        assert k in a[name] and k in b[name], (name, k)  # the keys left out exist
    sa = {k: v for k, v in a[name].items() if k not in wall}
    sb = {k: v for k, v in b[name].items() if k not in wall}
    diff = sorted(k for k in sa.keys() | sb.keys() if sa.get(k) != sb.get(k))
    assert not diff, f"{name}: {diff}"
def rows(path, drop_column):
    with open(path) as f:
        r = list(csv.DictReader(f))
    if drop_column:
        return [{k: v for k, v in row.items() if k not in wall} for row in r]
    return [row for row in r if row["key"] not in wall]
assert rows(slurm / "sweep.csv", True) == rows(local / "sweep.csv", True), "sweep.csv"
assert rows(slurm / "summary.csv", False) == rows(local / "summary.csv", False), "summary.csv"
print(f"slurm_sweep: {len(a)} summaries identical on both backends, wall-clock keys aside")
EOF
for seed in 1 2 3 4; do
  [ -f "$tmp/slurm/logs/c0-seed$seed.log" ] || fail "no logs/c0-seed$seed.log"
done

# 2. A job sbatch refuses: its message, exit 1.
rc=0
sweep --seeds 1 --backend slurm --partition nosuch --out "$tmp/refused" >"$tmp/refused.out" 2>&1 ||
  rc=$?
((rc == 1)) || fail "an unknown partition: exit $rc, expected 1: $(cat "$tmp/refused.out")"
if ! grep -q "sbatch refused the job array of 1 runs" "$tmp/refused.out" ||
  ! grep -qi "invalid partition" "$tmp/refused.out"; then
  fail "an unknown partition: $(cat "$tmp/refused.out")"
fi

# 3. Stopped after the first complete run, then resumed.
t0=$(now)
# The program itself in the background (not the function: its subshell would get the SIGINT).
"$ontogeny" sweep handeye "${short[@]}" --seeds 1-4 --backend slurm --out "$tmp/resume" \
  >"$tmp/stop.out" 2>&1 &
sweep_pid=$!
for _ in $(seq 600); do
  grep -qls '"complete": true' "$tmp"/resume/runs/*/summary.json 2>/dev/null && break
  kill -0 "$sweep_pid" 2>/dev/null || break
  sleep 0.1
done
kill -INT "$sweep_pid" 2>/dev/null || true
rc=0
wait "$sweep_pid" || rc=$?
sweep_pid=""
((rc == 130)) || fail "the stopped sweep exited $rc, expected 130: $(cat "$tmp/stop.out")"
grep -q "stopped (run the same command again to resume)" "$tmp/stop.out" ||
  fail "stopped sweep output: $(cat "$tmp/stop.out")"
job=$(cat "$tmp/resume/slurm/job")
[ -z "$(squeue --noheader --array --jobs="$job" --format=%i 2>/dev/null)" ] ||
  fail "job array $job still queued after the stopped sweep ended"
kept=$(grep -ls '"complete": true' "$tmp"/resume/runs/*/summary.json | sort || true)
nkept=$(echo "$kept" | grep -c . || true)
((nkept >= 1 && nkept < 4)) || fail "stopped with $nkept of 4 runs complete, expected 1 to 3"
# shellcheck disable=SC2086 # one path a line, none with spaces (mktemp's and the run names)
sha256sum $kept >"$tmp/kept.sha256"
sweep --seeds 1-4 --backend slurm --out "$tmp/resume" >"$tmp/resume.out" 2>&1 ||
  fail "the resumed sweep exited $?: $(cat "$tmp/resume.out")"
grep -q "4 runs; $((4 - nkept)) run now, $nkept already complete, 0 failed" "$tmp/resume.out" ||
  fail "resumed sweep output: $(cat "$tmp/resume.out")"
sha256sum --quiet -c "$tmp/kept.sha256" || fail "a run complete before was run again"
ndone=$(grep -ls '"complete": true' "$tmp"/resume/runs/*/summary.json | grep -c .)
((ndone == 4)) || fail "after resuming, $ndone of 4 runs complete"
echo "slurm_sweep: stopped with $nkept of 4 complete, resumed: $((4 - nkept)) run again, all" \
  "complete ($(seconds_since "$t0") s)"
echo "slurm_sweep: passed"
