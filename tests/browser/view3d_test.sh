#!/usr/bin/env bash
# The browser test of `agpush show --out X.html` (ctest: browser.view3d):
# writes a sample's page and a sheet's page of a small generated dataset and
# opens both in Debian's chromium (view3d_test.mjs). Skipped (exit 77) only
# when chromium is absent; a missing node or playwright-core fails, saying
# what installs it.
#
# Usage: tests/browser/view3d_test.sh SOURCE_DIR AGPUSH SCRATCH_DIR
set -euo pipefail
src=$1 agpush=$2 scratch=$3
chromium=/usr/bin/chromium
if [ ! -x "$chromium" ]; then
  echo "browser.view3d: skipped: no $chromium (tools/install-deps.sh --test installs Debian's chromium)"
  exit 77
fi
here=$src/tests/browser
fail() { echo "browser.view3d: $*" >&2; exit 1; }
command -v node >/dev/null || fail "no node command (tools/install-deps.sh --test installs Debian's nodejs)"
[ -f "$here/node_modules/playwright-core/package.json" ] ||
  fail "no playwright-core in $here/node_modules (tools/install-deps.sh --test runs npm ci there)"

rm -rf "$scratch" && mkdir -p "$scratch"
# The smoke scenario's first five: sample 0 is the tall box pushed at its top, which
# topples; the sheet has a row for each of the four labels.
"$agpush" generate "$src/scenarios/smoke.yaml" --count 5 --no-depth --jobs 2 --out "$scratch/smoke" >"$scratch/generate.log" 2>&1 ||
  { cat "$scratch/generate.log"; fail "agpush generate failed"; }
"$agpush" show "$scratch/smoke" --id 0 --out "$scratch/sample.html" >/dev/null
"$agpush" show "$scratch/smoke" --sheet --per-label 2 --out "$scratch/sheet.html" >/dev/null
grep -q '<h1 id="title">00000000  marshmallow_box upright  push top  label ' "$scratch/sample.html" ||
  fail "sample 0 is not the valid marshmallow_box push it was: $(grep -o '<h1 id="title">[^<]*' "$scratch/sample.html")"
node "$here/view3d_test.mjs" "$chromium" "$scratch/sample.html" "$scratch/sheet.html"
