"""Python threads flying cases in parallel (docs/python.md, "Threads"):
f111sim.run releases the GIL while C++ flies, so N threads should approach
N times the serial throughput on N free cores.

    PYTHONPATH=build/python python3 bench/python_threads.py [--cases 8] [--repeats 5]

Prints the median wall time of flying the cases serially and with 2
threads, and their ratio. Machines are shared: compare within one run.
"""

import argparse
import concurrent.futures
import json
import pathlib
import statistics
import time

import f111sim

SCENARIO = pathlib.Path(__file__).resolve().parent.parent / "data/scenarios/appendix_e.json"


def cases(count):
    base = json.loads(SCENARIO.read_text())
    out = []
    for i in range(count):
        scenario = json.loads(json.dumps(base))
        scenario["trim"]["mach"] = 0.6 + 0.2 * i / max(1, count - 1)
        out.append(scenario)
    return out


def fly_all(scenarios, threads):
    start, cpu_start = time.perf_counter(), time.process_time()
    if threads == 1:
        results = [f111sim.run(s) for s in scenarios]
    else:
        with concurrent.futures.ThreadPoolExecutor(threads) as pool:
            results = list(pool.map(f111sim.run, scenarios))
    elapsed = time.perf_counter() - start
    assert all(r.ok for r in results)
    return elapsed, (time.process_time() - cpu_start) / elapsed


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cases", type=int, default=8)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    scenarios = cases(args.cases)
    fly_all(scenarios[:1], 1)  # warm up (page cache, imports)
    serial, threaded = [], []
    for _ in range(args.repeats):  # interleaved, so that load changes hit both
        serial.append(fly_all(scenarios, 1))
        threaded.append(fly_all(scenarios, args.threads))
    s = statistics.median(wall for wall, _ in serial)
    t = statistics.median(wall for wall, _ in threaded)
    s_cpu = statistics.median(cpu for _, cpu in serial)
    t_cpu = statistics.median(cpu for _, cpu in threaded)
    # CPU seconds per wall second: 1 for one busy core; how many cores the
    # threads kept busy, which a loaded machine limits.
    print(f"{args.cases} Appendix E cases, median of {args.repeats}: serial {s:.3f} s "
          f"({s_cpu:.2f} cores busy), {args.threads} threads {t:.3f} s ({t_cpu:.2f} cores busy), "
          f"speed-up {s / t:.2f}x")


if __name__ == "__main__":
    main()
