#!/usr/bin/env bash
# The `f111sim track` command-line contract: exit statuses and messages.
#   cli_test.sh <f111sim binary> <case>
set -uo pipefail
source "$(dirname "$0")/../support/cli_helpers.sh"
start_cli_test "$@"

# Writes the text (printf escapes) to $work/<file> and runs
# `f111sim track --check` on it, expecting the exit status.
check_track_text() {  # expected_status file kind text
  printf '%b' "$4" > "$work/$2"
  run_expect "$1" track --check "$work/$2" --kind "$3"
}

case "$case_name" in
  check_bad_bank)
    check_track_text 2 bad.dat vbh '# t_s tas_mps phi_deg h_ft\n0 237 0 400\n1 237 95 400\n'
    expect_in "$err" "bad.dat:3: column 3 (phi_deg) = 95"
    expect_in "$err" "allowed: -90 < phi_deg < 90"
    ;;
  check_bad_time)
    check_track_text 2 bad.dat vbh '0 237 0 400\n1 237 5 400\n0.5 237 5 400\n'
    expect_in "$err" "bad.dat:3: column 1 (t_s) = 0.5"
    ;;
  check_wrong_kind)
    check_track_text 2 vban.csv vbh 't_s,tas_mps,phi_deg,an_g\n0,237,0,1\n1,237,0,2\n'
    expect_in "$err" "vban.csv:1: header"
    expect_in "$err" "kind vban, not vbh"
    run_expect 0 track --check "$work/vban.csv" --kind vban
    expect_in "$out" "valid vban track, 2 points, duration 1 s"
    ;;
  check_missing_file)
    run_expect 2 track --check "$work/none.dat" --kind vbh
    expect_in "$err" "none.dat"
    ;;
  unknown_kind)
    check_track_text 2 t.dat vph '0 237 0 400\n1 237 5 400\n'
    expect_in "$err" "kind = vph"
    ;;
  no_mode)
    run_expect 2 track --kind vbh
    expect_in "$err" "from-run"
    ;;
  from_run)
    run_expect 0 run "$repo/data/scenarios/appendix_e.json" --out "$work/run"
    for kind in vbh vban xyh; do
      run_expect 0 track --from-run "$work/run/all.csv" --kind $kind --out "$work/$kind.dat"
      run_expect 0 track --check "$work/$kind.dat" --kind $kind
      expect_in "$out" "valid $kind track, 801 points, duration 79.9667 s"
    done
    expect_in "$work/vbh.dat" "^# t_s tas_mps phi_deg h_ft"
    run_expect 0 track --from-run "$work/run/all.csv" --kind xyh --source response \
      --out "$work/xyh.csv"
    expect_in "$work/xyh.csv" "^t_s,xe_m,ye_m,h_ft$"
    run_expect 0 track --check "$work/xyh.csv" --kind xyh
    # A vbh track is not a vban one: its declared columns say so.
    run_expect 2 track --check "$work/vbh.dat" --kind vban
    expect_in "$err" "kind vbh, not vban"
    ;;
  from_waypoints)
    printf '# t_s tas_mps phi_deg h_ft\n0 237 0 400\n5 237 20 500\n10 240 30 800\n' > "$work/w.dat"
    printf '15 240 10 1000\n20 238 0 1000\n25 238 0 1000\n' >> "$work/w.dat"
    run_expect 0 track --from-waypoints "$work/w.dat" --kind vbh --rate-hz 20 --out "$work/t.csv"
    expect_in "$out" "501 points, duration 25 s"
    run_expect 0 track --check "$work/t.csv" --kind vbh
    head -n 4 "$work/w.dat" > "$work/few.dat"
    run_expect 2 track --from-waypoints "$work/few.dat" --kind vbh --rate-hz 20 --out "$work/t.csv"
    expect_in "$err" "few.dat: rows = 3"
    ;;
  *)
    echo "unknown case $case_name"; exit 1 ;;
esac
