#!/usr/bin/env bash
# Fails when a C++ file of the tree is not formatted as .clang-format says, and names each one
# with the first lines clang-format would change. Run from anywhere:
#   tests/format/check_format.sh SOURCE_ROOT
# Fix with: clang-format -i $(git ls-files '*.cc' '*.h')
set -euo pipefail
root=${1:-$(dirname "$0")/../..}
cd "$root"
command -v clang-format > /dev/null || { echo "check_format: clang-format is not installed (tools/install-deps.sh installs it)"; exit 1; }
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cc' '*.h' '*.cpp' '*.hpp')
else
  mapfile -t files < <(find . -path ./build -prune -o -path ./out -prune -o \( -name '*.cc' -o -name '*.h' \) -print)
fi
bad=0
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  if ! clang-format --dry-run --Werror "$f" > /dev/null 2>&1; then
    echo "not formatted: $f"
    { diff <(clang-format "$f") "$f" || true; } | head -n 6 | sed 's/^/    /'
    bad=$((bad + 1))
  fi
done
echo "check_format: ${#files[@]} files, $bad not formatted ($(clang-format --version))"
[ "$bad" -eq 0 ]
