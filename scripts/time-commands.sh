#!/usr/bin/env bash
# Times the whole f111sim commands of issue 16 (process start to exit) and
# prints the median, minimum and maximum of N repeats of each, with the
# machine noted. Report medians and ratios from one run: machines are shared.
#   scripts/time-commands.sh [F111SIM] [REPEATS]
# To compare two builds, run it with each in the same session (the data
# each build reads is its own source tree's: build_config.h).
# F111SIM defaults to build/bin/f111sim; REPEATS to 15.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
app="${1:-$here/build/bin/f111sim}"
repeats="${2:-15}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Appendix E with its manoeuvres repeated five times (a 400 s flight), at
# 1 Hz and at 60 Hz output.
python3 - "$here/data/scenarios/appendix_e.json" "$work" <<'PY'
import json, sys
base = json.load(open(sys.argv[1]))
base.pop("$schema", None)
for name, times, rate in (("e1", 1, 1), ("e5_1hz", 5, 1), ("e5_60hz", 5, 60)):
    s = dict(base, output_rate_hz=rate, manoeuvres=base["manoeuvres"] * times)
    json.dump(s, open(f"{sys.argv[2]}/{name}.json", "w"), indent=1)
PY

time_one() {  # label, command...
  local label="$1"
  shift
  python3 - "$repeats" "$label" "$@" <<'PY'
import resource, statistics, subprocess, sys, time
repeats, label, cmd = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
times, cpu = [], []
def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime
for _ in range(repeats):
    start, start_cpu = time.perf_counter(), child_cpu()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    times.append((time.perf_counter() - start) * 1e3)
    cpu.append((child_cpu() - start_cpu) * 1e3)
print(f"| {label} | {statistics.median(times):.1f} | {min(times):.1f} | {max(times):.1f} "
      f"| {statistics.median(cpu):.1f} |")
PY
}

echo "machine: $(uname -srm), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg); app: $app; $repeats repeats"
# Wall time is what a user sees; CPU time (user + system) is less disturbed
# by other load on a shared machine.
echo "| command (whole process) | median ms | min ms | max ms | median CPU ms |"
echo "|---|---|---|---|---|"
time_one "atmosphere --altitude-ft 10000 --mach 0.8" "$app" atmosphere --altitude-ft 10000 --mach 0.8
time_one "trim (30 000 kg, 26 deg, M 0.7, 400 ft)" "$app" trim --mass-kg 30000 --sweep-deg 26 \
  --mach 0.7 --altitude-ft 400
time_one "run Appendix E x1 (80 s, 1 Hz output)" "$app" run "$work/e1.json" --out "$work/o1"
time_one "run Appendix E x5 (400 s, 1 Hz output)" "$app" run "$work/e5_1hz.json" --out "$work/o5"
time_one "run Appendix E x5 (400 s, 60 Hz output)" "$app" run "$work/e5_60hz.json" \
  --out "$work/o60"
