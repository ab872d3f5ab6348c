#!/usr/bin/env bash
# The `f111sim track` command-line contract: exit statuses and messages.
#   cli_test.sh <f111sim binary> <case>
set -uo pipefail
bin="$1"
case_name="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
out="$work/stdout"; err="$work/stderr"
repo="$(cd "$(dirname "$0")/../.." && pwd)"

expect_status() {  # expected actual
  if [ "$1" != "$2" ]; then
    echo "expected exit status $1, got $2"; echo "stdout:"; cat "$out"; echo "stderr:"; cat "$err"; exit 1
  fi
}
expect_in() {  # file pattern
  if ! grep -q -- "$2" "$1"; then echo "missing '$2' in:"; cat "$1"; exit 1; fi
}

case "$case_name" in
  check_bad_bank)
    printf '# t_s tas_mps phi_deg h_ft\n0 237 0 400\n1 237 95 400\n' > "$work/bad.dat"
    "$bin" track --check "$work/bad.dat" --kind vbh > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "bad.dat:3: column 3 (phi_deg) = 95"
    expect_in "$err" "allowed: -90 < phi_deg < 90"
    ;;
  check_bad_time)
    printf '0 237 0 400\n1 237 5 400\n0.5 237 5 400\n' > "$work/bad.dat"
    "$bin" track --check "$work/bad.dat" --kind vbh > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "bad.dat:3: column 1 (t_s) = 0.5"
    ;;
  check_wrong_kind)
    printf 't_s,tas_mps,phi_deg,an_g\n0,237,0,1\n1,237,0,2\n' > "$work/vban.csv"
    "$bin" track --check "$work/vban.csv" --kind vbh > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "vban.csv:1: header"
    expect_in "$err" "kind vban, not vbh"
    "$bin" track --check "$work/vban.csv" --kind vban > "$out" 2> "$err"; expect_status 0 $?
    expect_in "$out" "valid vban track, 2 points, duration 1 s"
    ;;
  check_missing_file)
    "$bin" track --check "$work/none.dat" --kind vbh > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "none.dat"
    ;;
  unknown_kind)
    printf '0 237 0 400\n1 237 5 400\n' > "$work/t.dat"
    "$bin" track --check "$work/t.dat" --kind vph > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "kind = vph"
    ;;
  no_mode)
    "$bin" track --kind vbh > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "from-run"
    ;;
  from_run)
    "$bin" run "$repo/data/scenarios/appendix_e.json" --out "$work/run" > "$out" 2> "$err"
    expect_status 0 $?
    for kind in vbh vban xyh; do
      "$bin" track --from-run "$work/run/all.csv" --kind $kind --out "$work/$kind.dat" \
        > "$out" 2> "$err"; expect_status 0 $?
      "$bin" track --check "$work/$kind.dat" --kind $kind > "$out" 2> "$err"; expect_status 0 $?
      expect_in "$out" "valid $kind track, 801 points, duration 79.9667 s"
    done
    expect_in "$work/vbh.dat" "^# t_s tas_mps phi_deg h_ft"
    "$bin" track --from-run "$work/run/all.csv" --kind xyh --source response \
      --out "$work/xyh.csv" > "$out" 2> "$err"; expect_status 0 $?
    expect_in "$work/xyh.csv" "^t_s,xe_m,ye_m,h_ft$"
    "$bin" track --check "$work/xyh.csv" --kind xyh > "$out" 2> "$err"; expect_status 0 $?
    # A vbh track is not a vban one: its declared columns say so.
    "$bin" track --check "$work/vbh.dat" --kind vban > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "kind vbh, not vban"
    ;;
  from_waypoints)
    printf '# t_s tas_mps phi_deg h_ft\n0 237 0 400\n5 237 20 500\n10 240 30 800\n' > "$work/w.dat"
    printf '15 240 10 1000\n20 238 0 1000\n25 238 0 1000\n' >> "$work/w.dat"
    "$bin" track --from-waypoints "$work/w.dat" --kind vbh --rate-hz 20 --out "$work/t.csv" \
      > "$out" 2> "$err"; expect_status 0 $?
    expect_in "$out" "501 points, duration 25 s"
    "$bin" track --check "$work/t.csv" --kind vbh > "$out" 2> "$err"; expect_status 0 $?
    head -n 4 "$work/w.dat" > "$work/few.dat"
    "$bin" track --from-waypoints "$work/few.dat" --kind vbh --rate-hz 20 --out "$work/t.csv" \
      > "$out" 2> "$err"; expect_status 2 $?
    expect_in "$err" "few.dat: rows = 3"
    ;;
  *)
    echo "unknown case $case_name"; exit 1 ;;
esac
