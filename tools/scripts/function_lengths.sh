#!/usr/bin/env bash
# The house limit on function length (issue 32), measured as the issue
# measures it: Universal Ctags' function tags over sim, features, learning and
# tools, length = end line - start line + 1. It fails when a function is over
# 80 lines (except those in ALLOWED: documented hot kernels, at most one) or
# when 10 or more are over 60, and prints the longest either way.
#
# Usage: tools/scripts/function_lengths.sh [SOURCE_DIR]   (ctest: FunctionLengths)
set -euo pipefail
cd "${1:-$(dirname "$0")/../..}"
command -v ctags >/dev/null || { echo "function_lengths.sh: ctags not found (tools/install-deps.sh --test installs universal-ctags)" >&2; exit 1; }
ctags --version | grep -q 'Universal Ctags' || { echo "function_lengths.sh: ctags is not Universal Ctags" >&2; exit 1; }

readonly MAX=80 LONG=60 MAX_LONG=9
# name:file of a function allowed past MAX, with the reason in its comment.
readonly ALLOWED=()

lengths=$(ctags -R -x --languages=C++ --kinds-C++=f --fields=+ne --_xformat='%{end} %{line} %{name} %{input}' \
            sim features learning tools | awk '{print $1 - $2 + 1, $3, $4}' | sort -k1,1nr -k3,3 -k2,2)
echo "longest functions (lines name file):"
printf '%s\n' "$lengths" | awk 'NR <= 12 { print "  " $0 }'
status=0
over_max=$(printf '%s\n' "$lengths" | awk -v max=$MAX '$1 > max')
while read -r n name file; do
  [ -n "${n:-}" ] || continue
  allowed=0
  for a in "${ALLOWED[@]+"${ALLOWED[@]}"}"; do [ "$a" = "$name:$file" ] && allowed=1; done
  if [ $allowed = 0 ]; then
    echo "function_lengths.sh: $file: $name is $n lines (limit $MAX)" >&2
    status=1
  fi
done <<<"$over_max"
long=$(printf '%s\n' "$lengths" | awk -v long=$LONG '$1 > long' | wc -l)
echo "functions over $LONG lines: $long (limit $MAX_LONG)"
if [ "$long" -gt $MAX_LONG ]; then
  echo "function_lengths.sh: $long functions over $LONG lines (at most $MAX_LONG)" >&2
  status=1
fi
exit $status
