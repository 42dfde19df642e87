#!/usr/bin/env bash
# Formats the tree's C and C++ sources by .clang-format (Debian 12's clang-format 14, the
# version CI runs): `tools/format.sh` rewrites them, `tools/format.sh --check` fails on
# any file that would change (CI's formatting stage).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files 'src/*.cpp' 'src/*.hpp' 'include/*.hpp' 'include/*.h' \
  'tests/*.cpp' 'tests/*.hpp' 'examples/*.cpp' 'examples/*.c' 'examples/*.hpp')
if [[ ${1:-} == --check ]]; then
  clang-format --dry-run --Werror "${files[@]}" ||
    { echo "formatting: run tools/format.sh (clang-format -i) and commit the result"; exit 1; }
  echo "formatting: ${#files[@]} files as .clang-format has them"
else
  clang-format -i "${files[@]}"
fi
