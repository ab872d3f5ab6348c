#!/usr/bin/env bash
# Fails when a C++ file of the project is not formatted by the repo's
# .clang-format (fix with: clang-format -i FILE).
set -euo pipefail
cd "$1"
# Exit 77 = skipped (SKIP_RETURN_CODE in tests.cmake): a missing tool is
# not a pass.
FORMAT=$(command -v clang-format || command -v clang-format-14 || true)
if [ -z "$FORMAT" ]; then
  echo "SKIPPED: clang-format not installed (apt-get install clang-format): format not checked"
  exit 77
fi
git ls-files -co --exclude-standard -- 'include/*.h' 'src/*.cc' 'src/*.h' 'apps/*.cc' 'apps/*.h' 'tests/*.cc' \
  'tests/*.h' 'tools/*.cc' 'tools/*.h' 'bench/*.cc' 'examples/*.cc' 'examples/*.c' 'python/*.cc' 'python/*.h' |
  xargs "$FORMAT" --dry-run --Werror
echo "format ok"
