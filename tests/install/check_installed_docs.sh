#!/usr/bin/env bash
# The documentation an installed prefix carries (issue 28): share/doc/f111sim
# with the docs, their images and links, and the scenario schema; the man page
# share/man/man1/f111sim.1 rendered by groff and man without a warning and
# naming every command the installed f111sim lists; every installed data file's
# "$schema" resolving inside the prefix to that schema (and, with
# python3-jsonschema, the file valid against it); and the installed app's
# --help naming documentation that exists in the prefix, not a checkout's
# docs/. Needs nothing of the source or build tree (run_installed.sh calls it
# with the trees hidden).
#   check_installed_docs.sh <prefix>
set -euo pipefail
prefix="$(cd "$1" && pwd -P)"
doc="$prefix/share/doc/f111sim"
man_page="$prefix/share/man/man1/f111sim.1"
app="$prefix/bin/f111sim"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

fail() { echo "FAILED (installed docs): $*"; exit 1; }

echo "== installed documentation in $doc"
for file in scenarios.md embedding.md visualisation.md c_api.md python.md scenario.schema.json; do
  [ -s "$doc/$file" ] || fail "$doc/$file is missing"
done
compgen -G "$doc/images/*.png" > /dev/null || fail "$doc/images has no image"
pages=("$doc"/*.md)
[ "${#pages[@]}" -ge 20 ] || fail "only ${#pages[@]} pages in $doc"
# Every relative link of every page resolves inside the installed folder.
links=0
for page in "${pages[@]}"; do
  while IFS= read -r target; do
    target="${target%%#*}"
    [ -n "$target" ] || continue
    [ -e "$doc/$target" ] || fail "$(basename "$page") links to $target, not installed"
    links=$((links + 1))
  done < <(grep -o '](\([^)]*\))' "$page" | sed 's/^](//; s/)$//' | grep -v '^[a-z]*://' || true)
done
echo "${#pages[@]} pages, $links relative links, all resolve"

echo "== man page $man_page"
[ -s "$man_page" ] || fail "no man page at $man_page"
groff -man -Tutf8 -ww -P-cbou "$man_page" > "$tmp/groff.txt" 2> "$tmp/groff.err" ||
  fail "groff exited with status $?"
[ ! -s "$tmp/groff.err" ] || { cat "$tmp/groff.err"; fail "groff warned"; }
MANWIDTH=100 man --warnings=w -l "$man_page" 2> "$tmp/man.err" | col -b > "$tmp/man.txt" ||
  fail "man -l exited with status $?"
[ ! -s "$tmp/man.err" ] || { cat "$tmp/man.err"; fail "man -l warned"; }
# The commands, read from the installed app's own --help (and each command's,
# for nested ones such as export acmi).
subcommands_of() {
  "$app" "$@" --help | awk '/^Subcommands:/ {on = 1; next} on && /^  [^ ]/ {print $1}'
}
commands=()
for command in $(subcommands_of); do
  commands+=("$command")
  for nested in $(subcommands_of "$command"); do commands+=("$command $nested"); done
done
for expected in atmosphere trim linearize run validate track batch export "export acmi" tune; do
  printf '%s\n' "${commands[@]}" | grep -qx "$expected" ||
    fail "f111sim --help does not list '$expected' (the parse of its help broke)"
done
for command in "${commands[@]}"; do
  for rendered in "$tmp/groff.txt" "$tmp/man.txt"; do
    grep -q "^ *f111sim $command\$" "$rendered" || fail "no section 'f111sim $command' in $rendered"
  done
  # Every option the command's --help lists is in its section.
  for option in $("$app" $command --help | grep -o '^  --[a-z-]*' || true); do
    grep -q -- "$option" "$tmp/man.txt" || fail "$option of '$command' is not in the man page"
  done
done
grep -q "EXIT STATUS" "$tmp/man.txt" || fail "the man page has no EXIT STATUS"
echo "the man page renders without warnings and has all ${#commands[@]} commands: ${commands[*]}"

echo "== \$schema of the installed data files"
schemas=0
while IFS= read -r file; do
  reference="$(sed -n 's/^ *"\$schema": "\([^"]*\)".*/\1/p' "$file" | head -1)"
  [ -n "$reference" ] || continue
  case "$reference" in /* | *://*) fail "$file: \$schema $reference is not relative" ;; esac
  target="$(dirname "$file")/$reference"
  [ -f "$target" ] || fail "$file: \$schema $reference does not resolve ($target)"
  cmp -s "$target" "$doc/scenario.schema.json" || fail "$file: \$schema $reference is not the schema"
  case "$(cd "$(dirname "$target")" && pwd -P)/" in "$prefix/"*) ;; *) fail "$file: \$schema leaves the prefix" ;; esac
  schemas=$((schemas + 1))
done < <(find "$prefix/share/f111sim" -name '*.json')
[ "$schemas" -ge 19 ] || fail "only $schemas installed files have a \$schema (the 19 scenarios at least)"
if /usr/bin/python3 -c "import jsonschema" 2> /dev/null; then
  /usr/bin/python3 - "$prefix/share/f111sim" > "$tmp/validate.log" 2>&1 <<'PY' || { cat "$tmp/validate.log"; fail "jsonschema"; }
import json, os, sys
import jsonschema
checked = 0
for folder in ("scenarios", "studies"):
    root = os.path.join(sys.argv[1], folder)
    for name in sorted(os.listdir(root)) if os.path.isdir(root) else []:
        path = os.path.join(root, name)
        document = json.load(open(path))
        if "$schema" not in document or folder == "studies":
            continue  # a study's base is a template: its matrix fills it in
        schema = json.load(open(os.path.join(root, document["$schema"])))
        jsonschema.Draft202012Validator(schema).validate(document)
        checked += 1
print(f"{checked} installed scenarios valid against the schema their $schema names")
assert checked >= 19, checked
PY
  cat "$tmp/validate.log"
fi
echo "$schemas installed files' \$schema resolve to $doc/scenario.schema.json"

echo "== the installed app's --help names installed documentation"
"$app" --help > "$tmp/help.txt"
for command in "${commands[@]}"; do "$app" $command --help >> "$tmp/help.txt"; done
grep -q "Documentation: $doc/" "$tmp/help.txt" || fail "f111sim --help does not name $doc"
named=0
while IFS= read -r path; do
  [ -e "$path" ] || fail "--help names $path, which does not exist"
  named=$((named + 1))
done < <(grep -o "$doc/[A-Za-z_.]*[A-Za-z]" "$tmp/help.txt" | sort -u)
[ "$named" -ge 8 ] || fail "--help names only $named installed documents"
if grep -n "docs/[a-z_]*\.\(md\|json\)" "$tmp/help.txt" | grep -v "$doc/"; then
  fail "--help names a checkout's docs/ file"
fi
echo "--help names $named installed documents, all present"
