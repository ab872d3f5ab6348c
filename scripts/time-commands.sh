#!/usr/bin/env bash
# Times the whole f111sim commands of issue 16 (process start to exit) and
# prints, per build, the median, minimum and maximum wall time of N repeats
# and the median and minimum CPU time (user + system), with the machine noted.
#   scripts/time-commands.sh [F111SIM[,F111SIM...]] [REPEATS]
# F111SIM defaults to build/bin/f111sim; REPEATS to 15. With several builds
# (comma-separated) the repeats are interleaved, build after build, so that
# every build sees the same machine load, and each further build's row
# carries its CPU-time ratio to the first. Report medians and ratios from one
# run: machines are shared. Each build reads its own source tree's data
# (build_config.h).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
apps="${1:-$here/build/bin/f111sim}"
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

echo "machine: $(uname -srm), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg); $repeats repeats"

# Wall time is what a user sees; CPU time (user + system) is less disturbed
# by other load on a shared machine, and its minimum least of all.
python3 - "$repeats" "$apps" "$work" <<'PY'
import resource, statistics, subprocess, sys, time
repeats, apps, work = int(sys.argv[1]), sys.argv[2].split(","), sys.argv[3]
commands = [
    ("atmosphere --altitude-ft 10000 --mach 0.8", ["atmosphere", "--altitude-ft", "10000", "--mach", "0.8"]),
    ("trim (30 000 kg, 26 deg, M 0.7, 400 ft)",
     ["trim", "--mass-kg", "30000", "--sweep-deg", "26", "--mach", "0.7", "--altitude-ft", "400"]),
    ("run Appendix E x1 (80 s, 1 Hz output)", ["run", f"{work}/e1.json", "--out", f"{work}/o"]),
    ("run Appendix E x5 (400 s, 1 Hz output)", ["run", f"{work}/e5_1hz.json", "--out", f"{work}/o"]),
    ("run Appendix E x5 (400 s, 60 Hz output)", ["run", f"{work}/e5_60hz.json", "--out", f"{work}/o"]),
]

def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime

print("| command (whole process) | build | median ms | min ms | max ms | median CPU ms | min CPU ms | CPU ratio |")
print("|---|---|---|---|---|---|---|---|")
for label, args in commands:
    wall = {app: [] for app in apps}
    cpu = {app: [] for app in apps}
    for _ in range(repeats):
        for app in apps:
            start, start_cpu = time.perf_counter(), child_cpu()
            subprocess.run([app] + args, check=True, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
            wall[app].append((time.perf_counter() - start) * 1e3)
            cpu[app].append((child_cpu() - start_cpu) * 1e3)
    first = statistics.median(cpu[apps[0]])
    for i, app in enumerate(apps):
        ratio = "" if i == 0 else f"{statistics.median(cpu[app]) / first:.3f}"
        print(f"| {label} | {app} | {statistics.median(wall[app]):.1f} | {min(wall[app]):.1f} "
              f"| {max(wall[app]):.1f} | {statistics.median(cpu[app]):.1f} | {min(cpu[app]):.1f} "
              f"| {ratio} |")
PY
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
