#!/usr/bin/env bash
# The checkout's own references (issue 28): every examples/ folder is listed
# in examples/README.md, and every "$schema" of a shipped or test JSON file
# resolves, from where the file lies, to docs/scenario.schema.json.
#   check_checkout_docs.sh <source dir>
set -euo pipefail
source_dir="$(cd "$1" && pwd -P)"
fail() { echo "FAILED: $*"; exit 1; }

folders=0
for dir in "$source_dir"/examples/*/; do
  name="$(basename "$dir")"
  grep -q "^| \`$name\` |" "$source_dir/examples/README.md" ||
    fail "examples/$name is not a row of the table in examples/README.md"
  folders=$((folders + 1))
done
[ "$folders" -ge 6 ] || fail "only $folders example folders"
echo "all $folders example folders are listed in examples/README.md"

schemas=0
while IFS= read -r file; do
  reference="$(sed -n 's/^ *"\$schema": "\([^"]*\)".*/\1/p' "$file" | head -1)"
  [ -n "$reference" ] || continue
  target="$(cd "$(dirname "$file")" && realpath -m "$reference")"
  [ "$target" = "$source_dir/docs/scenario.schema.json" ] ||
    fail "${file#"$source_dir"/}: \$schema $reference resolves to $target"
  schemas=$((schemas + 1))
done < <(find "$source_dir/data" "$source_dir/tests" "$source_dir/examples" -name '*.json')
[ "$schemas" -ge 21 ] || fail "only $schemas files have a \$schema"
echo "$schemas files' \$schema resolve to docs/scenario.schema.json"
