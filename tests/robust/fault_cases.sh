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

# A level flight of 1e5 s simulated at 1 Hz output: 6e6 RK4 steps, over a minute
# unpaced on this machine (~3 us a step at best), for commands without --realtime.
very_long_flight() {
  patched "$SCENARIOS/table08_throttle_step.json" long.json \
    "s['output_rate_hz'] = 1; s['manoeuvres'][0]['duration_s'] = 1e5; s['manoeuvres'][0]['hold_s'] = 1e5"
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
    "$BIN" run long.json --out o --realtime=1 > out.txt 2> err.txt &
    pid=$!
    wait_for_rows $pid 3 o/all.csv
    signal_and_wait $pid $SIG
    cat err.txt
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
    "$BIN" batch m.json --out b --jobs 1 > out.txt 2> err.txt &
    pid=$!
    wait_for_rows $pid 3 "b/*/all.csv"
    signal_and_wait $pid INT
    cat out.txt err.txt | tail -5
    [ $got -eq 130 ] || fail "exit $got after SIGINT, wanted 130"
    [ "$(grep -c interrupted b/index.csv)" -eq 4 ] || fail "index.csv: $(cat b/index.csv)"
    ls b/*/summary.json > /dev/null || fail "no summary.json" ;;
  *) fail "unknown case" ;;
esac
echo "ok ($CASE)"
