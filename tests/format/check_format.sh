#!/usr/bin/env bash
# Fails when a C++ file of the project is not formatted by the repo's
# .clang-format (fix with: clang-format -i FILE).
set -euo pipefail
cd "$1"
if ! command -v clang-format > /dev/null; then
  echo "clang-format not installed: format not checked"
  exit 0
fi
git ls-files -co --exclude-standard -- 'include/*.h' 'src/*.cc' 'apps/*.cc' 'apps/*.h' 'tests/*.cc' \
  'tests/*.h' 'tools/*.cc' 'tools/*.h' 'bench/*.cc' 'examples/*.cc' 'python/*.cc' 'python/*.h' |
  xargs clang-format --dry-run --Werror
echo "format ok"
