#!/usr/bin/env python3
"""A black-box mutation campaign against the f111sim app (docs/robustness.md): mutated copies
of the shipped scenarios and tracks through `validate` and `track --check`, every result
classified by the exit contract. A campaign (seconds to minutes);
reproducible from --seed.

usage: mutation_campaign.py F111SIM SOURCE_DIR WORK_DIR [--cases N] [--seed S]

CTest runs 400 cases of it ("robust: black-box input mutation campaign"); source-code
mutants are tools/mutate.py's (DEVELOPERS.md).

A case is a finding when the exit status is not 0 or 2, when an exit 2 message does not name
the file, or when the message is a library's raw text ("json.exception", "basic_filebuf",
"filesystem error")."""
import argparse
import json
import pathlib
import random
import subprocess
import sys
from collections import Counter

EXTREMES = ["1e999", "-1e999", "1e308", "-1e308", "1e-320", "0", "-0", "1e16", "-1e9",
            "NaN", "\"x\"", "null", "true", "[]", "{}", "1.3969838619232178e-08", "4294967297"]
RAW = ("json.exception", "basic_filebuf", "filesystem error", "std::", "terminate")


def mutate_json(text, rng):
    kind = rng.choice(["number", "byte", "delete", "duplicate", "nest", "nul", "truncate"])
    if kind == "number":
        tokens = [i for i, c in enumerate(text) if c.isdigit() and (i == 0 or not text[i - 1].isalnum())]
        if tokens:
            i = rng.choice(tokens)
            j = i
            while j < len(text) and (text[j].isdigit() or text[j] in ".eE+-"):
                j += 1
            return kind, text[:i] + rng.choice(EXTREMES) + text[j:]
    if kind == "byte" and text:
        i = rng.randrange(len(text))
        return kind, text[:i] + chr(rng.randrange(1, 127)) + text[i + 1:]
    if kind == "delete" and text:
        i = rng.randrange(len(text))
        return kind, text[:i] + text[i + rng.randint(1, 20):]
    if kind == "duplicate" and text:
        i = rng.randrange(len(text))
        return kind, text[:i] + text[i:i + rng.randint(1, 200)] + text[i:]
    if kind == "nest":
        depth = rng.choice([10, 63, 65, 1000, 100000])
        return kind, text.replace("{", "[" * depth + "{", 1)
    if kind == "nul" and text:
        i = rng.randrange(len(text))
        return kind, text[:i] + "\0" + text[i:]
    return "truncate", text[:rng.randrange(max(1, len(text)))]


def mutate_track(text, rng):
    kind = rng.choice(["number", "cr", "bom", "nul", "delete", "truncate"])
    if kind == "cr":
        return kind, text.replace("\n", "\r")
    if kind == "bom":
        return kind, "\ufeff" + text
    return mutate_json(text, rng)


def classify(result, path):
    out = result.stdout + result.stderr
    if result.returncode not in (0, 2):
        return f"exit {result.returncode}"
    if result.returncode == 2 and path.name not in out and "command line" not in out:
        return "exit 2 without the file"
    if any(raw in out for raw in RAW):
        return "raw library message"
    return f"ok (exit {result.returncode})"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("app")
    parser.add_argument("source")
    parser.add_argument("work")
    parser.add_argument("--cases", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=15)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    src = pathlib.Path(args.source)
    work = pathlib.Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    scenarios = sorted((src / "data/scenarios").glob("*.json"))
    tracks = {p.name.split("_")[1].split(".")[0]: p for p in (src / "data/tracks").glob("*.dat")}
    track_texts = {k: "\n".join(p.read_text().splitlines()[:400]) + "\n" for k, p in tracks.items()}
    tally = Counter()
    findings = []
    for case in range(args.cases):
        if case % 4 == 3:
            kind_name = rng.choice(sorted(track_texts))
            mutation, text = mutate_track(track_texts[kind_name], rng)
            path = work / f"case{case}.dat"
            command = [args.app, "track", "--check", str(path), "--kind", kind_name]
            category = f"track/{mutation}"
        else:
            mutation, text = mutate_json(rng.choice(scenarios).read_text(), rng)
            path = work / f"case{case}.json"
            command = [args.app, "validate", str(path)]
            category = f"scenario/{mutation}"
        path.write_bytes(text.encode("utf-8", "surrogatepass"))
        try:
            result = subprocess.run(command, capture_output=True, text=True, errors="replace",
                                    timeout=60)
            verdict = classify(result, path)
        except subprocess.TimeoutExpired:
            verdict = "timeout"
        tally[(category, verdict)] += 1
        if not verdict.startswith("ok"):
            findings.append((case, category, verdict, path))
        else:
            path.unlink()
    for (category, verdict), count in sorted(tally.items()):
        print(f"{category:22} {verdict:26} {count}")
    print(f"{args.cases} cases, {len(findings)} findings")
    for case, category, verdict, path in findings[:20]:
        print(f"  case {case} ({category}): {verdict}: {path}")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
