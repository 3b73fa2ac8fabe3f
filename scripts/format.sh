#!/usr/bin/env bash
# clang-format 14 over the tracked C++ sources (.clang-format at the root).
#   bash scripts/format.sh          reformat in place
#   bash scripts/format.sh --check  list the files that differ and fail (CI's format gate)
# Formatting differs between clang-format versions, so only version 14 is accepted.
set -euo pipefail
cd "$(dirname "$0")/.."

tool=""
for candidate in clang-format-14 clang-format; do
  if command -v "$candidate" >/dev/null &&
     "$candidate" --version | grep -q 'version 14\.'; then
    tool="$candidate"
    break
  fi
done
if [ -z "$tool" ]; then
  echo "format: clang-format 14 not found (bash scripts/setup.sh installs clang-format-14)" >&2
  exit 2
fi

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -d '' files < <(git ls-files -z -- '*.cpp' '*.hpp' '*.h' '*.cc' | sort -zu)
else
  mapfile -d '' files < <(find . -path ./build\* -prune -o \
    \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.cc' \) -print0)
fi

if [ "${1:-}" = "--check" ]; then
  # One clang-format process for every file (one per file costs minutes on a loaded machine); each
  # violation is reported as "<file>:<line>:<col>: error: code should be clang-formatted".
  status=0
  report="$("$tool" --dry-run --Werror "${files[@]}" 2>&1)" || status=$?
  mapfile -t bad < <(grep -oE '^[^: ]+:[0-9]+:[0-9]+: error' <<<"$report" | cut -d: -f1 | sort -u)
  if [ ${#bad[@]} -gt 0 ]; then
    echo "format: ${#bad[@]} of ${#files[@]} files are not clang-formatted (fix: bash scripts/format.sh):"
    printf '  %s\n' "${bad[@]}"
    exit 1
  fi
  if [ $status -ne 0 ]; then  # failed without a formatting verdict (unreadable file, bad config)
    echo "format: $tool failed:" >&2
    printf '%s\n' "$report" | head -20 >&2
    exit 2
  fi
  echo "format: ${#files[@]} files clang-formatted"
else
  "$tool" -i "${files[@]}"
fi
