#!/usr/bin/env bash
# Formats every C++ file with the repository's .clang-format, or with --check lists the files
# that differ from it and fails (the test suite runs the check).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
command -v clang-format >/dev/null || { echo "format.sh: clang-format is missing (apt-get install clang-format)" >&2; exit 2; }
mapfile -t files < <(git ls-files '*.cpp' '*.h' 2>/dev/null || find app core physics widgets tests bench -name '*.cpp' -o -name '*.h')
if [[ ${1:-} == --check ]]; then
  bad=0
  for f in "${files[@]}"; do
    if ! clang-format --style=file "$f" | cmp -s - "$f"; then
      echo "not formatted: $f (bash scripts/format.sh)"
      bad=1
    fi
  done
  exit $bad
fi
clang-format -i --style=file "${files[@]}"
