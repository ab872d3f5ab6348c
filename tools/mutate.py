#!/usr/bin/env python3
"""The standing mutation campaign (DEVELOPERS.md, "Mutation testing"): each mutant declared in
tools/mutants.toml, a plausible bug, is put into a copy of the tree, the copy is rebuilt
incrementally and only the affected tests run. A mutant is killed when a test fails, survives
when they all pass. Prints the score and the survivors. Run on demand, never in CI: a full
campaign rebuilds one source file and relinks a test binary per mutant (minutes each on two
cores).

usage: tools/mutate.py [--workspace DIR] [--only ID[,ID...]] [--list] [--jobs N] [--rev REV]

The copy is the commit at HEAD (git archive; --rev another, e.g. to show that a mutant survived
the suite before the test that kills it), kept in WORKSPACE/tree with its own build folder
WORKSPACE/tree/build, configured once like a developer's (Release, -Werror, ccache) and reused,
so a second run rebuilds only what changed. CCACHE_BASEDIR is the copy's root, so the compiler
cache made by a build of the real tree serves the copy's first build too.

A mutant's `find` must occur exactly once in its file (else the list is stale and the tool stops).
A mutant whose copy does not compile is reported apart and left out of the score. A declared
`equivalent = "why"` mutant is run like the others but, if it survives, is reported as
equivalent, not as a survivor. The exit status is 0 when every non-equivalent mutant is killed.
"""
import argparse
import io
import os
import pathlib
import subprocess
import sys
import tarfile
import time
import tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_WORKSPACE = pathlib.Path(os.environ.get("TMPDIR", "/tmp")) / f"f111-mutate-{os.getuid()}"


def load_mutants(path):
    with open(path, "rb") as f:
        mutants = tomllib.load(f)["mutant"]
    seen = set()
    for m in mutants:
        for key in ("id", "file", "find", "replace", "targets", "tests"):
            if key not in m:
                sys.exit(f"{path}: mutant {m.get('id', '?')}: missing key {key}")
        if m["id"] in seen:
            sys.exit(f"{path}: duplicate mutant id {m['id']}")
        seen.add(m["id"])
    return mutants


def sync_tree(tree, rev):
    """Writes HEAD's files into the copy, touching only those that differ, so that the build
    folder's timestamps stay meaningful."""
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", "--format=tar", rev],
                             check=True, capture_output=True).stdout
    tree.mkdir(parents=True, exist_ok=True)
    wanted = set()
    changed = 0
    with tarfile.open(fileobj=io.BytesIO(archive)) as tar:
        for member in tar.getmembers():
            target = tree / member.name
            if member.isdir():
                target.mkdir(parents=True, exist_ok=True)
                continue
            if not member.isfile():
                continue
            wanted.add(target)
            data = tar.extractfile(member).read()
            if not target.exists() or target.read_bytes() != data:
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_bytes(data)
                os.chmod(target, member.mode)
                changed += 1
    for path in tree.rglob("*"):
        if path.is_file() and "build" not in path.relative_to(tree).parts[:1] and path not in wanted:
            path.unlink()
    return changed


def environment(tree):
    env = dict(os.environ)
    env["CCACHE_BASEDIR"] = str(tree)
    return env


def configure(tree, env):
    build = tree / "build"
    if (build / "CMakeCache.txt").exists():
        return
    subprocess.run(["cmake", "-S", str(tree), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                    "-DF111_WERROR=ON", "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache",
                    "-DCMAKE_C_COMPILER_LAUNCHER=ccache"], check=True, env=env,
                   stdout=subprocess.DEVNULL)


def build(tree, targets, jobs, env):
    result = subprocess.run(["cmake", "--build", str(tree / "build"), "-j", str(jobs), "--target",
                             *targets], env=env, capture_output=True, text=True)
    return result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]


def run_tests(tree, regex, timeout, env):
    result = subprocess.run(["ctest", "--test-dir", str(tree / "build"), "-R", regex,
                             "--timeout", str(timeout), "--stop-on-failure"], env=env,
                            capture_output=True, text=True)
    ran = "No tests were found" not in result.stdout + result.stderr
    not_run = [line.strip() for line in result.stdout.splitlines() if "Not Run" in line]
    if not_run:  # a test whose executable the mutant's targets did not build: not a kill
        sys.exit(f"tests not runnable (add their executables to the mutant's targets): "
                 f"{not_run[0]}")
    failed = [line.strip() for line in result.stdout.splitlines()
              if "***" in line or "(Failed)" in line]
    return ran, result.returncode != 0, failed


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workspace", type=pathlib.Path, default=DEFAULT_WORKSPACE)
    parser.add_argument("--mutants", type=pathlib.Path, default=ROOT / "tools" / "mutants.toml")
    parser.add_argument("--only", help="comma-separated mutant ids")
    parser.add_argument("--list", action="store_true", help="list the mutants and stop")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--timeout", type=int, default=600, help="per test, seconds")
    parser.add_argument("--rev", default="HEAD", help="the commit to mutate (default HEAD)")
    args = parser.parse_args()
    mutants = load_mutants(args.mutants)
    if args.only:
        wanted = args.only.split(",")
        unknown = sorted(set(wanted) - {m["id"] for m in mutants})
        if unknown:
            sys.exit(f"unknown mutant ids: {', '.join(unknown)}")
        mutants = [m for m in mutants if m["id"] in wanted]
    if args.list:
        for m in mutants:
            print(f"{m['id']:34} {m['file']:40} {m['tests']}")
        return 0
    tree = args.workspace / "tree"
    print(f"copy of {args.rev} in {tree}: {sync_tree(tree, args.rev)} files written", flush=True)
    env = environment(tree)
    configure(tree, env)
    for m in mutants:  # stale entries stop the run before any rebuild
        text = (tree / m["file"]).read_text()
        if text.count(m["find"]) != 1:
            sys.exit(f"mutant {m['id']}: `find` occurs {text.count(m['find'])} times in "
                     f"{m['file']} (must be once): the list is stale")
    targets = sorted({t for m in mutants for t in m["targets"]})
    ok, log = build(tree, targets, args.jobs, env)
    if not ok:
        sys.exit(f"the unmutated copy does not build:\n{log}")
    results = []
    for i, m in enumerate(mutants, 1):
        path = tree / m["file"]
        original = path.read_text()
        start = time.monotonic()
        path.write_text(original.replace(m["find"], m["replace"], 1))
        try:
            ok, log = build(tree, m["targets"], args.jobs, env)
            if not ok:
                errors = [line for line in log.splitlines() if "error:" in line]
                verdict, detail = "does not compile", (errors or log.strip().splitlines())[-1:]
            else:
                ran, failed, names = run_tests(tree, m["tests"], args.timeout, env)
                if not ran:
                    sys.exit(f"mutant {m['id']}: no test matches {m['tests']!r}")
                verdict = "killed" if failed else ("equivalent" if "equivalent" in m else "SURVIVED")
                detail = names[:1] if failed else [m.get("equivalent", "")]
        finally:
            path.write_text(original)
        # Rebuilt as HEAD at once: a later mutant's tests may call an executable this one built.
        restored, log = build(tree, m["targets"], args.jobs, env)
        if not restored:
            sys.exit(f"the copy does not rebuild after mutant {m['id']}:\n{log}")
        results.append((m, verdict, detail))
        print(f"[{i}/{len(mutants)}] {m['id']:34} {verdict:16} {time.monotonic() - start:6.0f} s  "
              f"{detail[0] if detail else ''}", flush=True)
    scored = [r for r in results if r[1] != "does not compile"]
    killed = sum(1 for r in scored if r[1] == "killed")
    equivalent = [r for r in scored if r[1] == "equivalent"]
    survivors = [r for r in scored if r[1] == "SURVIVED"]
    stillborn = [r for r in results if r[1] == "does not compile"]
    denominator = len(scored) - len(equivalent)
    score = 100.0 * killed / denominator if denominator else 100.0
    print(f"\n{len(results)} mutants: {killed} killed, {len(survivors)} survived, "
          f"{len(equivalent)} equivalent, {len(stillborn)} did not compile")
    print(f"mutation score {score:.1f} % ({killed}/{denominator}; "
          f"{100.0 * killed / len(scored) if scored else 100.0:.1f} % counting the equivalent)")
    for m, _, _ in survivors:
        print(f"  survivor {m['id']}: {m['file']}: {m.get('why', '')}")
    for m, _, _ in equivalent:
        print(f"  equivalent {m['id']}: {m['equivalent']}")
    for m, _, detail in stillborn:
        print(f"  did not compile {m['id']}: {detail[0] if detail else ''}")
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main())
