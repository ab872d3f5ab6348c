#!/usr/bin/env bash
# Regenerates the tables in docs/ that the code computes, between the
# markers <!-- BEGIN GENERATED: TOOL --> and <!-- END GENERATED: TOOL -->.
# CTest checks (tests/*/tests.cmake) fail while a table is out of date.
#   scripts/update-generated-docs.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"

replace_section() {  # file tool
  local file="$1" tool="$2" generated
  generated="$(mktemp)"
  "$build/bin/$tool" > "$generated" 2>/dev/null
  python3 - "$file" "$tool" "$generated" <<'PY'
import sys, re
path, tool, generated = sys.argv[1], sys.argv[2], open(sys.argv[3]).read()
text = open(path).read()
begin, end = f"<!-- BEGIN GENERATED: {tool} -->", f"<!-- END GENERATED: {tool} -->"
if begin not in text or end not in text:
    sys.exit(f"{path}: markers for {tool} not found")
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
open(path, "w").write(head + begin + "\n" + generated + end + tail)
PY
  rm -f "$generated"
  echo "updated $file ($tool)"
}

replace_section docs/atmosphere.md atmosphere_report
replace_section docs/fcs.md mode_table
replace_section docs/trim.md trim_envelope
replace_section docs/trim.md steady_trim_envelope

# docs/database.md's Appendix E table: a Python tool that flies the shipped scenario.
generated="$(mktemp -d)"
python3 tools/appendix_e_table.py "$build/bin/f111sim" data/scenarios/appendix_e.json "$generated" \
  > "$generated/table.md"
python3 - docs/database.md appendix_e_table "$generated/table.md" <<'PY'
import sys
path, tool, generated = sys.argv[1], sys.argv[2], open(sys.argv[3]).read()
text = open(path).read()
begin, end = f"<!-- BEGIN GENERATED: {tool} -->", f"<!-- END GENERATED: {tool} -->"
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
open(path, "w").write(head + begin + "\n" + generated + end + tail)
PY
rm -rf "$generated"
echo "updated docs/database.md (appendix_e_table)"
