#!/usr/bin/env bash
# check_coverage_script.sh usage|run REPO WORK: tests of scripts/coverage (tests/coverage/CMakeLists.txt).
#   usage: every usage and --out error is exit 2 with one message, before any build, and leaves
#          the paths as they were
#   run:   a whole run with --tests production_no_heap into WORK: exit 0, the marker, coverage.json
#          with the three percentages in [0, 100] for the production total and every file
set -euo pipefail
mode=$1 repo=$2 work=$3
script="$repo/scripts/coverage"
rm -rf "$work" && mkdir -p "$work"
fail() { echo "check_coverage_script: $*" >&2; exit 1; }

expect_usage_error() {  # description args...
  local what=$1; shift
  local rc=0
  "$script" "$@" > "$work/out.txt" 2> "$work/err.txt" || rc=$?
  [[ $rc -eq 2 ]] || fail "$what: exit $rc, expected 2 ($(cat "$work/err.txt"))"
  [[ $(wc -l < "$work/err.txt") -ge 1 ]] || fail "$what: no message on stderr"
  [[ ! -s "$work/out.txt" ]] || fail "$what: wrote to stdout"
}

if [[ $mode == usage ]]; then
  expect_usage_error "unknown argument" --frobnicate
  expect_usage_error "--out without a value" --out
  expect_usage_error "empty --out" --out ""
  expect_usage_error "--tests without a value" --tests
  mkdir "$work/theirs" && echo keep > "$work/theirs/file.txt"
  expect_usage_error "existing directory without the marker" --out "$work/theirs"
  grep -q 'output_exists' "$work/err.txt" || fail "the refusal does not name output_exists"
  [[ $(cat "$work/theirs/file.txt") == keep ]] || fail "the refused directory was changed"
  echo data > "$work/a-file"
  expect_usage_error "--out names a regular file" --out "$work/a-file" --force
  [[ $(cat "$work/a-file") == data ]] || fail "the refused file was changed"
  ln -s "$work/theirs" "$work/a-link"
  expect_usage_error "--out names a link" --out "$work/a-link" --force
  expect_usage_error "--out in a missing directory" --out "$work/missing/cov"
  expect_usage_error "--build names a file" --out "$work/cov" --build "$work/a-file"
  [[ ! -e "$work/cov" ]] || fail "a refused run created its --out"
  ls -a "$work" | grep -q '\.coverage\.' && fail "a refused run left a staging directory"
  "$script" --help | grep -q -- '--out DIR' || fail "--help does not describe --out"
  echo "check_coverage_script: usage errors ok"
  exit 0
fi

[[ $mode == run ]] || fail "mode must be usage or run"
"$script" --out "$work/cov" --build "$work/build" --tests production_no_heap
[[ -e "$work/cov/.imsmc-output" ]] || fail "no marker in the output"
for f in coverage.json gcov/coverage.xml gcov/index.html mcdc/report.txt mcdc/html/index.html; do
  [[ -s "$work/cov/$f" ]] || fail "missing $f"
done
python3 - "$work/cov/coverage.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
def check(where, figures, nullable):
    for kind in ("line", "branch", "mcdc"):
        v = figures[kind]
        if v is None and nullable:
            continue
        assert isinstance(v, (int, float)) and 0 <= v <= 100, f"{where}.{kind} = {v!r}"
check("production", doc["production"], False)
assert doc["files"], "no file measured"
assert "production/src/production_c.cc" in doc["files"], "the C interface is not measured"
for path, figures in doc["files"].items():
    assert path.startswith("production/"), f"{path} is outside the production scope"
    check(path, figures, True)
PY
# A second run replaces the directory it wrote (the marker), an --out it did not write is refused.
"$script" --out "$work/cov" --build "$work/build" --tests production_no_heap
echo "check_coverage_script: run ok"
