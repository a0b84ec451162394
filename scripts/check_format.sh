#!/usr/bin/env bash
# Checks every tracked C++ file against .clang-format (clang-format 14, Debian's
# `apt-get install clang-format`). Prints each file that would change; exit 1 if any.
#   bash scripts/check_format.sh          check
#   bash scripts/check_format.sh --fix    reformat in place
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "clang-format not found (apt-get install clang-format)" >&2; exit 2; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [[ "${1:-}" == "--fix" ]]; then
  clang-format -i "${files[@]}"
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "needs formatting: $f"
    bad=$((bad + 1))
  fi
done
echo "$bad of ${#files[@]} C++ files need formatting"
[[ $bad -eq 0 ]]
