#!/usr/bin/env bash
# Fault and regression cases of the robustness campaign (docs/robustness.md,
# issue 15), one per CTest entry: fault_cases.sh F111SIM SOURCE_DIR WORK_DIR CASE.
# Each case checks the exit status AND what was said and written. Exit 77 =
# skipped (the environment cannot stage the fault, e.g. no tmpfs mount).
set -uo pipefail
BIN=$1
SRC=$2
WORK=$3/$4
CASE=$4
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
SCENARIOS=$SRC/data/scenarios

fail() { echo "FAIL ($CASE): $*"; exit 1; }
skip() { echo "SKIPPED ($CASE): $*"; exit 77; }

# expect STATUS PATTERN CMD...: runs CMD, wants exit STATUS and stderr+stdout matching PATTERN.
expect() {
  local want=$1 pattern=$2
  shift 2
  "$@" > out.txt 2> err.txt
  local got=$?
  cat out.txt err.txt | tail -n 20
  [ "$got" -eq "$want" ] || fail "exit $got, wanted $want: $*"
  grep -Eq -- "$pattern" out.txt err.txt || fail "no /$pattern/ in the output of: $*"
}

# A scenario with one field replaced (python: the shipped file stays as is).
patched() { # SOURCE OUT PYTHON-STATEMENT(s) on `s`
  python3 - "$1" "$2" "$3" << 'PY'
import json, sys
s = json.load(open(sys.argv[1]))
exec(sys.argv[3])
json.dump(s, open(sys.argv[2], "w"))
PY
}

long_flight() { # a level flight of 600 s simulated: run with --realtime, it lasts 600 s of wall time
  patched "$SCENARIOS/table08_throttle_step.json" long.json \
    "s['manoeuvres'][0]['duration_s'] = 600; s['manoeuvres'][0]['hold_s'] = 600"
}

# A level flight long by construction for commands without --realtime: at
# 1000 Hz it takes 2.4 million RK4 steps before the fuel runs out (about 2400 s
# simulated; 1e5 s asked), over ten seconds unpaced at this machine's fastest
# (~3 us a step), against the half second its first rows take to appear.
very_long_flight() {
  patched "$SCENARIOS/table08_throttle_step.json" long.json \
    "s['simulation_rate_hz'] = 1000; s['output_rate_hz'] = 1; s['manoeuvres'][0]['duration_s'] = 1e5; s['manoeuvres'][0]['hold_s'] = 1e5"
}

# The signal tests' synchronisation (issue 25): wait until the flight has written
# rows (so its signal handlers are installed), then check that it is still
# running before signalling it. A flight that ended first fails the test with
# that reason instead of passing or failing by luck.
# wait_for_rows PID MIN_ROWS FILE-GLOB
wait_for_rows() {
  local pid=$1 want=$2 glob=$3
  for _ in $(seq 600); do
    kill -0 "$pid" 2> /dev/null || fail "the flight ended before it could be signalled: not synchronised"
    # shellcheck disable=SC2086
    [ "$(cat $glob 2> /dev/null | wc -l)" -gt "$want" ] && return 0
    sleep 0.1
  done
  kill -KILL "$pid"
  fail "no $want rows in $glob within 60 s"
}

# signal_and_wait PID SIG: signals a flight that is certainly running and waits
# at most 30 s for it to end; sets `got` to its exit status.
signal_and_wait() {
  local pid=$1 sig=$2
  kill -0 "$pid" 2> /dev/null || fail "the flight ended before SIG$sig: not synchronised"
  kill -"$sig" "$pid"
  for _ in $(seq 300); do
    kill -0 "$pid" 2> /dev/null || break
    sleep 0.1
  done
  if kill -0 "$pid" 2> /dev/null; then
    kill -KILL "$pid"
    wait "$pid"
    fail "still running 30 s after SIG$sig: killed"
  fi
  wait "$pid"
  got=$?
}

json_field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

mount_tmpfs() { # DIR SIZE [ro]
  mkdir -p "$1"
  mount -t tmpfs -o "size=$2${3:+,$3}" tmpfs "$1" 2> /dev/null || return 1
  return 0
}

case $CASE in
  tiny_output_rate)  # item 1: 1.4e-8 Hz overflowed the step ratio (SIGFPE)
    patched "$SCENARIOS/appendix_e.json" s.json "s['output_rate_hz'] = 1.3969838619232178e-08"
    expect 2 "output_rate_hz.*simulation steps per output sample" "$BIN" validate s.json
    expect 2 "output_rate_hz" "$BIN" run s.json --out o
    [ ! -e o ] || fail "run created outputs for an invalid scenario"
    patched "$SCENARIOS/appendix_e.json" s.json "s['output_rate_hz'] = 1e-300"
    expect 2 "output_rate_hz" "$BIN" validate s.json ;;
  tiny_output_rate_batch)  # item 1 in a batch: the bad case fails alone, the index is written
    patched "$SCENARIOS/table08_throttle_step.json" m.json \
      "s = {'base': s, 'axes': [{'name': 'rate', 'pointer': '/output_rate_hz', 'values': [10, 1.4e-08]}]}"
    expect 2 "output_rate_hz" "$BIN" batch m.json --out b --jobs 1
    expect 1 "1 ok, 1 failed" "$BIN" batch m.json --out b --jobs 1 --keep-going --no-plots
    grep -q "output_rate_hz" b/index.csv || fail "index.csv does not say why the case failed" ;;
  number_overflow)  # item 6: 1e999 named by file, line:column and pointer
    sed 's/"mass_kg": 30000/"mass_kg": 1e999/' "$SCENARIOS/table08_throttle_step.json" > s.json
    expect 2 "s.json:4:[0-9]+: number 1e999 does not fit a double .*/aircraft/mass_kg" \
      "$BIN" validate s.json
    printf '{"base": "%s", "axes": [{"name": "m", "pointer": "/aircraft/mass_kg", "values": [1e999]}]}' \
      "$SCENARIOS/table08_throttle_step.json" > m.json
    expect 2 "m.json:1:[0-9]+: number 1e999 .*/axes/0/values/0" "$BIN" batch m.json --out b ;;
  deep_nesting)  # item 7: 100 000 '[' refused at once
    python3 -c "print('[' * 100000)" > deep.json
    expect 2 "deep.json:1:65: JSON nested more than 64" "$BIN" validate deep.json
    python3 -c "print('{\"base\": ' + '[' * 100000)" > m.json
    expect 2 "nested more than 64" "$BIN" batch m.json --out b ;;
  file_size_cap)  # item 7: a 17 MB scenario is refused by size, not parsed
    python3 -c "print('{\"title\": \"' + 'x' * (17 << 20) + '\"}')" > big.json
    expect 2 "too large" "$BIN" validate big.json ;;
  nul_byte)  # item 11: a NUL byte no longer ends the scenario silently
    printf '{"title": "a",\n "aircraft": {}\0}' > s.json
    expect 2 "s.json:2:[0-9]+: NUL byte" "$BIN" validate s.json
    { head -5 "$SRC/data/tracks/table18_vbh.dat"; printf '1 2\0 3 4\n'; } > t.dat
    expect 2 "t.dat.*line 6.*NUL byte" "$BIN" track --check t.dat --kind vbh ;;
  scenario_not_a_file)  # item 11: a directory, FIFO or symlink loop is named as such
    mkdir d.json && mkfifo f.json && ln -s loop.json loop.json
    expect 2 "d.json.*a directory" "$BIN" validate d.json
    expect 2 "f.json.*FIFO" timeout 10 "$BIN" run f.json --out o
    expect 2 "loop.json.*symbolic link loop" "$BIN" validate loop.json
    expect 2 "missing.json.*no such file" "$BIN" validate missing.json ;;
  database_is_directory)  # item 11: a database file that is a directory
    mkdir -p data/database && cp "$SRC"/data/database/*.json data/database/
    rm data/database/propulsion.json && mkdir data/database/propulsion.json
    expect 2 "propulsion.json.*a directory" "$BIN" run "$SCENARIOS/table08_throttle_step.json" \
      --data-dir data --out o
    [ ! -e o ] || fail "outputs created before the database was checked"
    expect 2 "propulsion.json.*a directory" "$BIN" trim --data-dir data --mass-kg 30000 \
      --sweep-deg 26 --mach 0.6 --altitude-ft 10000
    patched "$SCENARIOS/table08_throttle_step.json" s.json "s['aircraft']['data_dir'] = 'data'"
    expect 2 "/aircraft/data_dir.*propulsion.json" "$BIN" validate s.json ;;
  negative_fuel_flow)  # item 11: the mass would rise
    mkdir -p data/database && cp "$SRC"/data/database/*.json data/database/
    python3 - << 'PY'
import json
p = "data/database/propulsion.json"
d = json.load(open(p))
data = d["tables"]["fuel_flow"]["data"]
def negate(x): return [negate(v) for v in x] if isinstance(x, list) else -abs(x) - 1
d["tables"]["fuel_flow"]["data"] = negate(data)
json.dump(d, open(p, "w"))
PY
    patched "$SCENARIOS/table08_throttle_step.json" s.json "s['aircraft']['data_dir'] = 'data'"
    expect 2 "propulsion.json.*fuel_flow.*negative fuel flow" "$BIN" run s.json --out o ;;
  inertia_not_definite)  # item 11: named file and table, before any output exists
    mkdir -p data/database && cp "$SRC"/data/database/*.json data/database/
    python3 - << 'PY'
import json
p = "data/database/mass_properties.json"
d = json.load(open(p))
def big(x): return [big(v) for v in x] if isinstance(x, list) else 1e9
d["tables"]["Ixz"]["data"] = big(d["tables"]["Ixz"]["data"])
json.dump(d, open(p, "w"))
PY
    patched "$SCENARIOS/table08_throttle_step.json" s.json "s['aircraft']['data_dir'] = 'data'"
    expect 2 "mass_properties.json.*tables.Ixz.*positive definite" "$BIN" run s.json --out o
    [ ! -e o ] || fail "outputs created before the database was checked" ;;
  track_line_ends)  # item 11: CR-only and BOM tracks read as the LF one
    T=$SRC/data/tracks/table18_vbh.dat
    "$BIN" track --check "$T" --kind vbh > lf.txt || fail "the shipped track does not check"
    tr '\n' '\r' < "$T" > cr.dat
    { printf '\xEF\xBB\xBF'; sed 's/$/\r/' "$T"; } > bom.dat
    for f in cr.dat bom.dat; do
      "$BIN" track --check $f --kind vbh > $f.txt || fail "$f: exit $?: $(cat $f.txt)"
      diff <(sed 's/[^ ]*\.dat//g' lf.txt) <(sed 's/[^ ]*\.dat//g' $f.txt) || fail "$f reads differently"
    done ;;
  dangling_out)  # issue 27 smaller item: a dangling-symlink --out said "File exists"
    ln -s nowhere/o o
    expect 2 "--out = o: a dangling symbolic link \(to nowhere/o" "$BIN" run "$SCENARIOS/appendix_e.json" --out o
    expect 2 "--out = o: a dangling symbolic link" "$BIN" batch "$SRC/data/studies/velocity_bleed_off.json" --out o
    [ ! -e nowhere ] || fail "created the link's target" ;;
  batch_out_is_file)  # item 11: no raw filesystem error
    : > afile
    expect 2 "--out = afile.*not a folder" "$BIN" batch "$SRC/data/studies/velocity_bleed_off.json" --out afile
    expect 2 "--out = afile.*not a folder" "$BIN" run "$SCENARIOS/appendix_e.json" --out afile ;;
  nan_options)  # item 11: NaN is not in any range
    expect 2 "--mach.*not a finite number" "$BIN" atmosphere --altitude-ft 1000 --mach nan
    expect 2 "--tas-mps.*not a finite number" "$BIN" atmosphere --altitude-ft 1000 --tas-mps nan
    expect 2 "--rate-hz.*not a finite number" "$BIN" run "$SCENARIOS/appendix_e.json" --rate-hz nan --out o ;;
  waypoint_cap)  # item 11: 20 000 waypoints no longer exhaust the memory
    python3 -c "
print('# t_s tas_mps phi_deg h_ft')
for i in range(20000): print(i, 250, 0, 1000)" > w.dat
    expect 2 "too many waypoints.*6 to 1000" "$BIN" track --from-waypoints w.dat --rate-hz 10 --kind vbh --out t.dat ;;
  stdout_full)  # item 2: every command's stdout is checked
    [ -w /dev/full ] || skip "no /dev/full"
    for args in "atmosphere --altitude-ft 1000" "validate $SCENARIOS/appendix_e.json" \
      "track --check $SRC/data/tracks/table18_vbh.dat --kind vbh" \
      "trim --mass-kg 30000 --sweep-deg 26 --mach 0.6 --altitude-ft 10000"; do
      $BIN $args > /dev/full 2> err.txt
      got=$?
      [ $got -eq 1 ] || fail "$args > /dev/full: exit $got"
      grep -q "cannot write the standard output" err.txt || fail "$args: $(cat err.txt)"
    done ;;
  summary_is_directory)  # item 2: --out d where d/summary.json is a directory
    mkdir -p o/summary.json
    expect 1 "cannot write .*summary.json" "$BIN" run "$SCENARIOS/table08_throttle_step.json" --out o ;;
  full_disk)  # item 2: a 200 kB tmpfs; exit 1 with a message, never "success"
    mount_tmpfs disk 200k || skip "cannot mount a tmpfs here (needs root or CAP_SYS_ADMIN)"
    trap 'umount disk' EXIT
    "$BIN" run "$SCENARIOS/appendix_e.json" --out disk/o > out.txt 2> err.txt
    got=$?
    tail -3 err.txt
    [ $got -eq 1 ] || fail "run on a full disk: exit $got"
    grep -Eq "cannot write|No space left" err.txt || fail "no message about the full disk"
    # The exit status is 1 above; the console must not claim success either.
    if grep -q "Flight completed" out.txt; then fail "a full disk reported as success"; fi
    [ ! -s disk/o/summary.json ] || json_field disk/o/summary.json "d['status']" > /dev/null ||
      fail "summary.json is cut"
    rm -rf disk/o
    "$BIN" batch "$SRC/data/studies/velocity_bleed_off.json" --out disk/b --jobs 1 --no-plots > out.txt 2> err.txt
    got=$?
    [ $got -eq 1 ] || fail "batch on a full disk: exit $got"
    grep -Eq "cannot write disk/b/index.csv: No space left on device" err.txt ||
      fail "batch: no message naming index.csv" ;;
  readonly_out)  # item 2: a read-only --out (a read-only tmpfs: root ignores file modes)
    mount_tmpfs ro 1m ro || skip "cannot mount a read-only tmpfs here (needs root)"
    trap 'umount ro' EXIT
    # Found before flying: bad usage of --out (exit 2), naming it and why.
    expect 2 "--out = ro/o: Read-only file system" "$BIN" run "$SCENARIOS/table08_throttle_step.json" --out ro/o
    expect 2 "--out = ro: cannot create the output file" "$BIN" run "$SCENARIOS/table08_throttle_step.json" --out ro
    expect 2 "cannot|Read-only" "$BIN" batch "$SRC/data/studies/velocity_bleed_off.json" --out ro/b --jobs 1 ;;
  sigint_run|sigterm_run)  # item 5: summary.json "interrupted", exit 130 / 143
    SIG=INT; WANT=130
    [ $CASE = sigterm_run ] && SIG=TERM && WANT=143
    long_flight
    "$BIN" run long.json --out o --realtime=1 > bg_out.txt 2> bg_err.txt &
    pid=$!
    wait_for_rows $pid 3 o/all.csv
    signal_and_wait $pid $SIG
    cat bg_err.txt
    [ $got -eq $WANT ] || fail "exit $got after SIG$SIG, wanted $WANT"
    [ "$(json_field o/summary.json "d['status']")" = interrupted ] || fail "summary.json status"
    [ "$(json_field o/summary.json "d['failure']['kind']")" = interrupted ] || fail "failure.kind"
    rows=$(wc -l < o/all.csv)
    for f in long lat xyz mass drag; do
      [ "$(wc -l < o/$f.csv)" -eq "$rows" ] || fail "$f.csv has not the rows of all.csv"
    done ;;
  sigint_batch)  # item 5 in a batch: the index lists every case, exit 130
    very_long_flight
    patched long.json m.json \
      "s = {'base': s, 'axes': [{'name': 'mass', 'pointer': '/aircraft/mass_kg', 'values': [28000, 29000, 30000, 31000]}]}"
    "$BIN" batch m.json --out b --jobs 1 > bg_out.txt 2> bg_err.txt &
    pid=$!
    wait_for_rows $pid 3 "b/*/all.csv"
    signal_and_wait $pid INT
    cat bg_out.txt bg_err.txt | tail -5
    [ $got -eq 130 ] || fail "exit $got after SIGINT, wanted 130"
    [ "$(grep -c interrupted b/index.csv)" -eq 4 ] || fail "index.csv: $(cat b/index.csv)"
    ls b/*/summary.json > /dev/null || fail "no summary.json" ;;
  folder_lock)  # issue 27 item 2: a second writer is refused at once, naming the holder
    long_flight
    "$BIN" run long.json --out o --realtime=1 > bg_out.txt 2> bg_err.txt &
    pid=$!
    wait_for_rows $pid 3 o/all.csv
    [ "$(json_field o/summary.json "d['status']")" = running ] || fail "no running mark while flying"
    grep -q "run long.json --out o" o/summary.json || fail "the running mark holds no command"
    expect 2 "--out = o: in use by another f111sim \(pid $pid" "$BIN" run long.json --out o
    expect 2 "in use by another f111sim \(pid $pid" "$BIN" export acmi o --out x.acmi
    expect 2 "in use by another f111sim \(pid $pid" "$BIN" export acmi o
    [ ! -e x.acmi ] && [ ! -e o/flight.acmi ] || fail "export wrote from a folder in use"
    # The refused writers left the flight alone: it still writes rows of one width.
    signal_and_wait $pid INT
    [ $got -eq 130 ] || fail "exit $got after SIGINT"
    awk -F, 'NR == 1 { n = NF } NF != n { exit 1 }' o/all.csv || fail "all.csv has rows of another width"
    "$BIN" export acmi o --out x.acmi > /dev/null || fail "export of the committed folder failed"
    # Batches: the same lock, also against a run.
    very_long_flight
    patched long.json m.json \
      "s = {'base': s, 'axes': [{'name': 'mass', 'pointer': '/aircraft/mass_kg', 'values': [28000, 29000]}]}"
    "$BIN" batch m.json --out b --jobs 1 > bg_out.txt 2> bg_err.txt &
    pid=$!
    wait_for_rows $pid 3 "b/*/all.csv"
    [ "$(json_field b/summary.json "d['status']")" = running ] || fail "batch: no running mark"
    expect 2 "in use by another f111sim \(pid $pid" "$BIN" batch m.json --out b --jobs 1
    expect 2 "in use by another f111sim \(pid $pid" "$BIN" batch m.json --out b --shard 1/2
    expect 2 "in use by another f111sim \(pid $pid" "$BIN" run long.json --out b
    signal_and_wait $pid TERM
    [ $got -eq 143 ] || fail "batch: exit $got after SIGTERM"
    [ "$(json_field b/summary.json "d['status']")" = interrupted ] || fail "batch summary not interrupted" ;;
  sigkill_heals)  # issue 27 item 1: SIGKILL leaves "running"; readers refuse it; a rerun heals it
    "$BIN" run "$SCENARIOS/appendix_e.json" --out o > /dev/null || fail "first run failed"
    long_flight
    "$BIN" run long.json --out o --realtime=1 > bg_out.txt 2> bg_err.txt &
    pid=$!
    wait_for_rows $pid 3 o/all.csv
    # all.csv held the first run's rows: wait for the second's mark too.
    for _ in $(seq 100); do grep -q '"status": "running"' o/summary.json && break; sleep 0.1; done
    wait_for_rows $pid 3 o/all.csv
    kill -KILL $pid
    wait $pid
    [ "$(json_field o/summary.json "d['status']")" = running ] || fail "SIGKILL left a committed summary"
    expect 2 "status = running.*not committed" "$BIN" export acmi o --out x.acmi
    expect 2 "status running: the run folder is not committed" /usr/bin/python3 "$SRC/scripts/f111sim-plot" o --out p
    # The rerun takes the folder at once (the kernel dropped the dead writer's lock).
    expect 0 "Flight completed|Outputs in o" "$BIN" run "$SCENARIOS/appendix_e.json" --out o
    [ "$(json_field o/summary.json "d['status']")" = ok ] || fail "the rerun did not commit"
    "$BIN" export acmi o --out x.acmi > /dev/null || fail "export after the rerun" ;;
  rerun_removes_own)  # issue 27 item 1: a rerun removes its own earlier files, no other
    mkdir o && "$BIN" run "$SCENARIOS/appendix_e.json" --out o --acmi o/flight.acmi > /dev/null || fail "first run"
    "$BIN" export acmi o --out o/second.acmi > /dev/null || fail "export into the folder"
    echo "mine" > o/notes.txt
    [ -s o/flight.acmi ] && [ -s o/second.acmi ] || fail "no ACMI files"
    expect 0 "removed 9 file\(s\).* an earlier f111sim run wrote in o" \
      "$BIN" run "$SCENARIOS/table08_throttle_step.json" --out o
    [ ! -e o/flight.acmi ] && [ ! -e o/second.acmi ] || fail "the earlier run's ACMI files stayed"
    [ "$(cat o/notes.txt)" = mine ] || fail "a file f111sim did not write was removed"
    [ "$(json_field o/summary.json "d['scenario']['title']")" = "$(json_field "$SCENARIOS/table08_throttle_step.json" "d['title']")" ] ||
      fail "summary.json is not the rerun's"
    # A batch of 2 cases after one of 4: the 2 earlier extra case folders go.
    patched "$SCENARIOS/table08_throttle_step.json" m4.json \
      "s = {'base': s, 'axes': [{'name': 'mass', 'pointer': '/aircraft/mass_kg', 'values': [28000, 29000, 30000, 31000]}]}"
    patched "$SCENARIOS/table08_throttle_step.json" m2.json \
      "s = {'base': s, 'axes': [{'name': 'mass', 'pointer': '/aircraft/mass_kg', 'values': [28000, 29000]}]}"
    "$BIN" batch m4.json --out b --jobs 2 --no-plots > /dev/null || fail "4-case batch"
    mkdir -p b/mine && echo x > b/mine/keep.txt && echo x > b/004-31000/keep.txt
    "$BIN" export acmi b/003-30000 > /dev/null || fail "export acmi into a case folder"
    expect 0 "removed .* an earlier f111sim run wrote in b" "$BIN" batch m2.json --out b --jobs 2 --no-plots
    # 2 new, and case 4's folder kept for the file f111sim did not write
    [ "$(ls -d b/00?-* | wc -l)" -eq 3 ] || fail "case folders: $(ls b)"
    [ -e b/mine/keep.txt ] && [ -e b/004-31000/keep.txt ] || fail "a file f111sim did not write was removed"
    [ ! -e b/004-31000/all.csv ] || fail "the earlier case 4's all.csv stayed"
    [ ! -e b/003-30000 ] || fail "the earlier case 3 stayed" ;;
  sigpipe_run)  # issue 27 item 3: a closed stdout does not end the flight
    "$BIN" run "$SCENARIOS/appendix_e.json" --out o 2> err.txt | head -1 > head.txt
    got=${PIPESTATUS[0]}
    [ "$got" -eq 0 ] || fail "exit $got with stdout closed (141 = killed by SIGPIPE)"
    grep -q "standard output was closed" err.txt || fail "no note about the closed stdout: $(cat err.txt)"
    [ "$(json_field o/summary.json "d['status']")" = ok ] || fail "summary.json not ok"
    [ "$(json_field o/summary.json "d['console_lost']")" = "Broken pipe" ] || fail "summary does not say the console was lost"
    end=$(json_field o/summary.json "d['manoeuvres'][-1]['end_time_s']")
    last=$(tail -1 o/all.csv | cut -d, -f1)
    python3 -c "import sys; sys.exit(abs(float('$last') - float('$end')) > 0.02)" ||
      fail "all.csv ends at $last s, the flight at $end s"
    # A batch the same: its tables and summary are written after the console has gone.
    "$BIN" batch "$SRC/data/studies/velocity_bleed_off.json" --out b --no-plots 2> err.txt | true
    got=${PIPESTATUS[0]}
    [ "$got" -eq 0 ] || fail "batch: exit $got with stdout closed: $(tail -3 err.txt)"
    [ "$(json_field b/summary.json "d['status']")" = ok ] || fail "batch summary.json not ok"
    ls b/*.md > /dev/null || fail "batch: no tables written"
    grep -q "f111sim batch: the standard output was closed" err.txt || fail "batch: no note about the closed stdout" ;;
  sighup_run)  # issue 27 item 3: SIGHUP as SIGTERM: exit 129, summary interrupted
    long_flight
    "$BIN" run long.json --out o --realtime=1 > bg_out.txt 2> bg_err.txt &
    pid=$!
    wait_for_rows $pid 3 o/all.csv
    signal_and_wait $pid HUP
    [ $got -eq 129 ] || fail "exit $got after SIGHUP, wanted 129"
    [ "$(json_field o/summary.json "d['status']")" = interrupted ] || fail "summary.json status" ;;
  output_aliases)  # issue 27 item 4: outputs that alias the run's own files
    "$BIN" run "$SCENARIOS/table08_throttle_step.json" --out o > /dev/null || fail "first run"
    cp o/all.csv all.before
    expect 2 "--acmi = o/all.csv: it is the run's own" "$BIN" run "$SCENARIOS/appendix_e.json" --out o --acmi o/all.csv
    expect 2 "--acmi = o/./summary.json: it is the run's own" "$BIN" run "$SCENARIOS/appendix_e.json" --out o --acmi o/./summary.json
    expect 2 "--acmi = s.json: it is the scenario" bash -c "cp '$SCENARIOS/appendix_e.json' s.json && '$BIN' run s.json --out o2 --acmi s.json"
    expect 2 "--out = o/all.csv: it is the run's" "$BIN" export acmi o --out o/all.csv
    ln -s o/summary.json link.json
    expect 2 "--out = link.json: it is the run's" "$BIN" export acmi o --out link.json
    cmp -s o/all.csv all.before || fail "all.csv was changed" ;;
  merge_verifies)  # issue 27 item 6: --merge checks each shard came from this matrix
    patched "$SCENARIOS/table08_throttle_step.json" m.json \
      "s = {'base': s, 'axes': [{'name': 'mass', 'pointer': '/aircraft/mass_kg', 'values': [28000, 29000, 30000]}]}"
    for k in 1 2; do "$BIN" batch m.json --out b --jobs 1 --no-plots --shard $k/2 > /dev/null || fail "shard $k"; done
    cp -r b good
    expect 0 "Merged 2 shard indexes" "$BIN" batch m.json --out b --merge 2 --no-plots
    # The matrix changed after the shards ran.
    patched m.json m2.json "s['base']['aircraft']['sweep_deg'] = 30"
    rm -rf b && cp -r good b
    expect 2 "matrix_hash.*another matrix" "$BIN" batch m2.json --out b --merge 2 --no-plots
    # A deleted case folder is not "ok".
    rm -rf b && cp -r good b && rm -rf b/002-*
    expect 2 "the index says ok, but .*summary.json is missing" "$BIN" batch m.json --out b --merge 2 --no-plots
    # A foreign row: a case of shard 1 in shard 2's index.
    rm -rf b && cp -r good b && sed -n 2p b/index.shard-1-of-2.csv >> b/index.shard-2-of-2.csv
    expect 2 "a foreign row" "$BIN" batch m.json --out b --merge 2 --no-plots
    # A shard still running (or killed) is not merged.
    rm -rf b && cp -r good b && sed -i 's/"status": "ok"/"status": "running"/' b/summary.shard-2-of-2.json
    expect 2 "summary.shard-2-of-2.json.*status running" "$BIN" batch m.json --out b --merge 2 --no-plots
    expect 2 "--merge.*2 to 100000" "$BIN" batch m.json --out b --merge 1
    expect 2 "--shard.*N <= 100000" "$BIN" batch m.json --out b --shard 2/100001
    [ ! -e b/index.shard-2-of-100001.csv ] || fail "shard 2/100001 ran" ;;
  export_checks)  # issue 27 smaller items: export acmi reads only one whole committed flight
    "$BIN" run "$SCENARIOS/table08_throttle_step.json" --out o > /dev/null || fail "run"
    cp -r o crlf && sed -i 's/$/\r/' crlf/all.csv
    expect 0 "Wrote" "$BIN" export acmi crlf --out crlf.acmi   # CR LF reads as LF
    "$BIN" export acmi o --out lf.acmi > /dev/null && cmp -s lf.acmi crlf.acmi || fail "CR LF all.csv exported differently"
    cp -r o inf && sed -i '3s/^\([^,]*\),[^,]*,/\1,inf,/' inf/all.csv
    expect 2 "all.csv:3.*inf.*not a finite number" "$BIN" export acmi inf --out x.acmi
    cp -r o back && python3 - << 'PY'
rows = open("back/all.csv").read().splitlines(True)
rows[2], rows[3] = rows[3], rows[2]
open("back/all.csv", "w").writelines(rows)
PY
    expect 2 "all.csv:4: t_s.*each later than the one before" "$BIN" export acmi back --out x.acmi
    cp -r o dup && sed -n 3p o/all.csv >> dup/all.csv
    expect 2 "t_s.*each later than the one before" "$BIN" export acmi dup --out x.acmi
    cp -r o head && head -1 o/all.csv > head/all.csv
    expect 2 "rows = 0.*the run wrote no samples" "$BIN" export acmi head --out x.acmi
    cp -r o bad && printf '{"status": "ok", ' > bad/summary.json
    expect 2 "not JSON at byte" "$BIN" export acmi bad --out x.acmi
    grep -q "json.exception" err.txt && fail "a raw parser message"
    cp -r o foreign && echo '{"title": "another"}' > foreign/summary.json
    expect 2 "status = \(none\).*not the summary.json of an f111sim run" "$BIN" export acmi foreign --out x.acmi
    "$BIN" run "$SCENARIOS/appendix_e.json" --out other > /dev/null || fail "run appendix_e"
    cp -r o mixed && cp other/summary.json mixed/summary.json
    expect 2 "all.csv and summary.json are not from one run" "$BIN" export acmi mixed --out x.acmi
    [ ! -e x.acmi ] || fail "an ACMI file was written from a bad folder" ;;
  environment_bounds)  # issue 27 smaller items: refused by validate, not failing at t = 0
    for case in "wind:{'speed_mps': 1e300, 'from_deg': 270}:/environment/wind/speed_mps" \
      "wind:{'speed_mps': 10, 'from_deg': 270, 'down_mps': -1e6}:/environment/wind/down_mps" \
      "shear:{'model': 'mil_f_8785c_log', 'wind_20ft_mps': 1e308, 'from_deg': 0}:/environment/shear/wind_20ft_mps" \
      "gusts:[{'start_s': 1, 'length_m': 100, 'amplitude_mps': 1e6, 'axis': 'w'}]:/environment/gusts/0/amplitude_mps" \
      "turbulence:{'model': 'dryden', 'intensity': 'light', 'wind_20ft_mps': 1e6}:/environment/turbulence/wind_20ft_mps" \
      "turbulence:{'model': 'dryden', 'sigma_u_mps': 2, 'sigma_v_mps': 2, 'sigma_w_mps': 2, 'length_u_m': 1e-3, 'length_v_m': 100, 'length_w_m': 100}:/environment/turbulence/length_u_m"; do
      key=${case%%:*} rest=${case#*:}
      value=${rest%:*} pointer=${rest##*:}
      patched "$SCENARIOS/appendix_e.json" s.json "s['environment'] = {'$key': $value}"
      expect 2 "$pointer.*out of range" "$BIN" validate s.json
    done
    # The bounds leave the specifications' air alone: severe turbulence, 10 m scale lengths.
    patched "$SCENARIOS/appendix_e.json" s.json \
      "s['environment'] = {'turbulence': {'model': 'dryden', 'sigma_u_mps': 2, 'sigma_v_mps': 2, 'sigma_w_mps': 2, 'length_u_m': 10, 'length_v_m': 10, 'length_w_m': 10}}"
    expect 0 "Flight completed" "$BIN" run s.json --out o ;;
  big_seeds)  # issue 27 item 8: seeds to 2^53, also on a batch seed axis from 3e9
    patched "$SCENARIOS/table08_throttle_step.json" s.json \
      "s['environment'] = {'turbulence': {'model': 'dryden', 'intensity': 'light', 'seed': 9007199254740992}}; s['manoeuvres'][0]['duration_s'] = 2"
    expect 0 "valid" "$BIN" validate s.json
    patched s.json m.json "s = {'base': s, 'axes': [{'name': 'seed', 'pointer': '/environment/turbulence/seed', 'values': {'from': 3e9, 'count': 2}}]}"
    expect 0 "2 ok, 0 failed" "$BIN" batch m.json --out b --jobs 1 --no-plots ;;
  batch_memory)  # issue 27 item 7: 800 distinct drag indices at --jobs 1 peak below 150 MB
    [ -x /usr/bin/time ] || skip "no /usr/bin/time (Debian package 'time')"
    patched "$SCENARIOS/table08_throttle_step.json" m.json \
      "s.pop('\$schema', None); s['manoeuvres'][0]['duration_s'] = 2; s = {'base': s, 'axes': [{'name': 'drag', 'pointer': '/aircraft/drag_index', 'values': {'from': 0, 'count': 800}}]}"
    /usr/bin/time -v "$BIN" batch m.json --out b --jobs 1 --no-plots > out.txt 2> time.txt
    tail -2 out.txt
    grep -q "^800 cases" out.txt || fail "the batch did not run its 800 cases: $(tail -3 time.txt)"
    peak_kb=$(awk -F: '/Maximum resident set size/ { print $2 + 0 }' time.txt)
    echo "peak RSS ${peak_kb} kB"
    [ "$peak_kb" -gt 0 ] && [ "$peak_kb" -lt 153600 ] || fail "peak RSS ${peak_kb} kB, not below 150 MB" ;;
  altitude_below_ground)  # issue 27 smaller item: an altitude change to -2600 ft
    patched "$SCENARIOS/table14_altitude_change.json" s.json "s['manoeuvres'][0]['altitude_change_ft'] = -3600"
    expect 2 "/manoeuvres/0/altitude_change_ft: -3600 ft from the trim altitude 1000 ft is below the ground" "$BIN" validate s.json
    expect 2 "below the ground" "$BIN" run s.json --out o
    [ ! -e o ] || fail "outputs created for an invalid scenario"
    # A later manoeuvre starts where the flight is: its generator refuses the change at its start.
    patched "$SCENARIOS/table14_altitude_change.json" s.json \
      "m = dict(s['manoeuvres'][0]); m['altitude_change_ft'] = -9000; s['manoeuvres'][0]['duration_s'] = 20; s['manoeuvres'].append(m)"
    expect 1 "manoeuvre 2 .*altitude_change_ft = -9000: the target altitude is below the ground" "$BIN" run s.json --out o
    [ "$(json_field o/summary.json "d['failure']['manoeuvre']")" = 2 ] || fail "summary.json: not manoeuvre 2's failure" ;;
  track_too_fast)  # issue 27 smaller item: a track implying Mach 5 flew "ok" without a word
    awk '/^#/ { print; next } { $2 = $2 * 7.2; print }' "$SRC/data/tracks/table18_vbh.dat" > fast_vbh.dat
    expect 2 "fast_vbh.dat:3: column 2 \(tas_mps\) = 1711.7: the track asks for Mach 5" "$BIN" track --check fast_vbh.dat --kind vbh
    awk '/^#/ { print; next } { $2 = $2 * 7.2; $3 = $3 * 7.2; print }' "$SRC/data/tracks/table18_xyh.dat" > fast_xyh.dat
    expect 2 "fast_xyh.dat:4: .*the track implies Mach 5.*from the row before" "$BIN" track --check fast_xyh.dat --kind xyh
    # Mach 2.5 and below stay allowed (the shipped tracks, and twice their speed).
    awk '/^#/ { print; next } { $2 = $2 * 2; print }' "$SRC/data/tracks/table18_vbh.dat" > double.dat
    expect 0 "" "$BIN" track --check double.dat --kind vbh ;;
  error_commits_summary)  # issue 27: an error after the running mark commits a summary saying why
    mkdir -p o/all.csv
    expect 2 "o/all.csv.*cannot create the output file" "$BIN" run "$SCENARIOS/appendix_e.json" --out o
    [ "$(json_field o/summary.json "d['status']")" = failed ] || fail "run: the summary still says $(json_field o/summary.json "d['status']")"
    [ "$(json_field o/summary.json "d['failure']['kind']")" = error ] || fail "run: failure.kind"
    mkdir -p b/index.csv
    expect 1 "cannot write b/index.csv: Is a directory" "$BIN" batch "$SRC/data/studies/velocity_bleed_off.json" --out b --no-plots
    [ "$(json_field b/summary.json "d['status']")" = failed ] || fail "batch: the summary still says running"
    json_field b/summary.json "d['failure']['reason']" | grep -q "index.csv: Is a directory" || fail "batch: failure.reason" ;;
  *) fail "unknown case" ;;
esac
echo "ok ($CASE)"
