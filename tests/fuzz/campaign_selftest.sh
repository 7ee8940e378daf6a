#!/usr/bin/env bash
# Self-test of the mutation campaign: against broken-imsmc.sh it must exit 1 and name each kind
# of contract violation (two stderr lines on exit 2, a timeout, an exit code outside 0-2) with
# the failing input kept, and exit 2 on a usage error. Usage: campaign_selftest.sh REPO DRIVER
set -euo pipefail
repo=$1 driver=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/imsmc-campaign-selftest.XXXXXX")
trap 'rm -rf "$out"' EXIT
status=0
"$repo/scripts/mutation-campaign" --runs 40 --seed 3 --jobs 2 --timeout 0.5 \
  --imsmc "$repo/tests/fuzz/broken-imsmc.sh" --driver "$driver" --out "$out" >"$out/log" 2>&1 || status=$?
fail() { echo "campaign self-test: $1"; cat "$out/log"; exit 1; }
[[ $status -eq 1 ]] || fail "exit $status, expected 1"
for why in "exit 2 with 2 lines on stderr" "timeout (0.5" "exit 3"; do
  grep -qF "$why" "$out"/failures/*.txt || fail "no failure reported as \"$why\""
done
[[ $(find "$out/failures" -name '*.input' | wc -l) -eq 40 ]] || fail "not every failing input was kept"
grep -q "contract violations: 40 " "$out/log" || fail "the summary does not count 40 violations"
usage=0
"$repo/scripts/mutation-campaign" --runs abc --imsmc "$repo/tests/fuzz/broken-imsmc.sh" --driver "$driver" \
  --out "$out/usage" >/dev/null 2>&1 || usage=$?
[[ $usage -eq 2 ]] || fail "--runs abc: exit $usage, expected 2"
echo "campaign self-test: ok"
