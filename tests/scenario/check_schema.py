"""The published JSON Schema and the C++ validator agree on scenario files.

    /usr/bin/python3 check_schema.py REPO_DIR F111SIM_BINARY

Uses Debian's python3-jsonschema (scripts/setup-deps.sh), hence the system
interpreter. Checks that docs/scenario.schema.json is a valid draft 2020-12
schema and is what `f111sim validate --schema` prints, then runs both
validators on every fixture and shipped scenario:
  tests/scenario/fixtures/valid/*.json, data/scenarios/*.json: both accept;
  tests/scenario/fixtures/invalid/*.json: both reject;
  tests/scenario/fixtures/invalid_semantic/*.json: f111sim rejects, the
    schema accepts (rules a JSON Schema cannot state: check_spec's ranges
    and consistency rules, output rate dividing the simulation rate, the
    airspeed's Mach number, duplicate keys, data_dir existing).
"""
import glob
import json
import os
import subprocess
import sys

try:
    import jsonschema
except ImportError:
    sys.exit("python3-jsonschema is missing: run scripts/setup-deps.sh")

repo, f111sim = sys.argv[1], sys.argv[2]
schema_path = os.path.join(repo, "docs", "scenario.schema.json")
with open(schema_path) as f:
    schema = json.load(f)
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)

failures = []
printed = subprocess.run([f111sim, "validate", "--schema"], capture_output=True, text=True)
if printed.returncode != 0 or json.loads(printed.stdout) != schema:
    failures.append(f"{schema_path} differs from `f111sim validate --schema`; regenerate it with "
                    "f111sim validate --schema > docs/scenario.schema.json")


def schema_accepts(path):
    try:
        with open(path) as f:
            document = json.load(f)
    except ValueError as e:
        return False, f"JSON syntax: {e}"
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
    return not errors, "; ".join(
        "/" + "/".join(str(p) for p in e.absolute_path) + ": " + e.message for e in errors)


def f111sim_accepts(path):
    run = subprocess.run([f111sim, "validate", path], capture_output=True, text=True)
    if run.returncode not in (0, 2):
        failures.append(f"{path}: f111sim validate exited {run.returncode}: {run.stderr}")
    return run.returncode == 0, (run.stdout + run.stderr).strip()


def files(*parts):
    return sorted(glob.glob(os.path.join(repo, *parts, "*.json")))


fixtures = os.path.join("tests", "scenario", "fixtures")
cases = ([(p, True, True) for p in files(fixtures, "valid") + files("data", "scenarios")] +
         [(p, False, False) for p in files(fixtures, "invalid")] +
         [(p, False, True) for p in files(fixtures, "invalid_semantic")])
for path, cpp_expected, schema_expected in cases:
    cpp, cpp_says = f111sim_accepts(path)
    by_schema, schema_says = schema_accepts(path)
    name = os.path.relpath(path, repo)
    if cpp != cpp_expected:
        failures.append(f"{name}: f111sim {'accepts' if cpp else 'rejects'} it: {cpp_says}")
    if by_schema != schema_expected:
        failures.append(f"{name}: the schema {'accepts' if by_schema else 'rejects'} it: "
                        f"{schema_says}")
    print(f"{name}: f111sim {'accepts' if cpp else 'rejects'}, "
          f"schema {'accepts' if by_schema else 'rejects'}")

if len(cases) < 20:
    failures.append(f"only {len(cases)} files found under {repo}")
for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)
