#!/usr/bin/env bash
# runner_selftest.sh IMSMC_EXE REPO_ROOT: runs run_doc_blocks.sh on fixture/runner_cases.md and
# checks its verdict on every block (and that it fails overall).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
expected=(ok ok FAIL ERROR skip FAIL ok FAIL ok FAIL)
status=0
out=$(IMSMC_DOC_CASES=64 "$here/run_doc_blocks.sh" "$here/fixture/runner_cases.md" "$1" "$2") || status=$?
echo "$out"
fail() { echo "runner_selftest: $*" >&2; exit 1; }
[[ $status -eq 1 ]] || fail "runner exit $status, expected 1 (some blocks fail)"
mapfile -t got < <(echo "$out" | sed -nE 's/^[^:]+:[0-9]+: block [0-9]+: ([A-Za-z]+).*/\1/p')
[[ "${got[*]}" == "${expected[*]}" ]] || fail "verdicts '${got[*]}', expected '${expected[*]}'"
grep -q "skip (needs a network; equivalent: the block above)" <<<"$out" || fail "skip reason not printed"
grep -q "missing: absent.json" <<<"$out" || fail "missing file not named"
grep -qF "directive before a \`\`\`text block" <<< "$out" || fail "directive before text not reported"
grep -q "10 blocks, 6 failed" <<< "$out" || fail "wrong totals"
echo "runner_selftest: all ${#expected[@]} verdicts as expected"
