#!/usr/bin/env bash
# One style for every C++ source (.clang-format). `scripts/format.sh` rewrites the files in
# place; `scripts/format.sh --check` changes nothing and fails, naming each file, when one
# differs from the style (the test "SourcesFollowTheStyle" runs it, so `make test` does).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
tool="$(command -v clang-format-14 || command -v clang-format || true)"
if [ -z "$tool" ]; then
  echo "format: clang-format-14 not found (scripts/install-deps.sh installs it)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h' 2>/dev/null | grep -v '^tools/' ||
                     find engine sandbox tests bench \( -name '*.cpp' -o -name '*.h' \) | sort)
if [ "${1:-}" = "--check" ]; then
  bad=0
  for f in "${files[@]}"; do
    if ! "$tool" --dry-run -Werror "$f" >/dev/null 2>&1; then
      echo "format: $f differs from .clang-format (run scripts/format.sh)" >&2
      bad=1
    fi
  done
  exit $bad
fi
"$tool" -i "${files[@]}"
