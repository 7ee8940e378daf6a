#!/usr/bin/env bash
# check_pil_report.sh PIL WORK IMSMC MOTOR_CHECK: runs `scripts/pil --target all` into WORK/out
# (cross builds in WORK/build) and checks its pil-report.json: 20 runs (5 cores x 2 targets x
# fp_contract off/fast), every one judged with no mismatch, every fault injection caught, the
# expected row counts, and plausible costs. The instruction counter is checked against its
# model: under -icount shift=8 an instruction takes 2^8 ns of guest time and the MPS2 SysTick
# runs at 25 MHz (40 ns), so 1000 instructions are exactly 6400 ticks in every trace.
set -euo pipefail
pil=$1 work=$2 imsmc=$3 motor_check=$4
mkdir -p "$work"
rm -rf "$work/out"
"$pil" --target all --out "$work/out" --build "$work/build" --imsmc "$imsmc" --motor-check "$motor_check"
report="$work/out/pil-report.json"
errors=0
bad() { echo "check_pil_report: $*" >&2; errors=$((errors + 1)); }

grep -q '"ok": true,' "$report" || bad "report not ok"
runs=$(grep -c '"core": ' "$report")
[[ $runs -eq 20 ]] || bad "expected 20 runs, found $runs"
# num NAME LINE: the first number field NAME of a run (the fault injection's fields come later).
num() { grep -o "\"$1\": [0-9]*" <<< "$2" | head -n 1 | sed 's/.*: //'; }
while IFS= read -r line; do
  core=$(sed -n 's/.*"core": "\([a-z_]*\)".*/\1/p' <<< "$line")
  target=$(sed -n 's/.*"target": "\([a-z0-9-]*\)".*/\1/p' <<< "$line")
  contract=$(sed -n 's/.*"fp_contract": "\([a-z]*\)", "samples".*/\1/p' <<< "$line")
  what="$target $core $contract"
  [[ $line == *'"ok": true'* ]] || bad "$what: not ok"
  [[ $line == *'"caught": true}'* ]] || bad "$what: fault injection not caught"
  [[ $(num mismatch "$line") -eq 0 ]] || bad "$what: mismatches"
  case $core in
    pr_sector_*) want_samples=300 want_rows=300 ;;
    motor_discrete) want_samples=500 want_rows=499 ;;  # transitions between consecutive rows
    *) want_samples=500 want_rows=500 ;;
  esac
  [[ $(num samples "$line") -eq $want_samples ]] || bad "$what: samples $(num samples "$line") != $want_samples"
  [[ $(num rows_judged "$line") -eq $want_rows ]] || bad "$what: rows judged $(num rows_judged "$line") != $want_rows"
  stats=$(sed -n 's/.*"insns_per_step": {"min": \([0-9]*\), "median": \([0-9]*\), "max": \([0-9]*\)}.*/\1 \2 \3/p' <<< "$line")
  read -r lo mid hi <<< "$stats"
  if ! [[ ${lo:-0} -ge 20 && $lo -le $mid && $mid -le $hi && $hi -le 5000 ]]; then bad "$what: insns per step '$stats'"; fi
  for f in text_bytes stack_bytes step_text_bytes; do
    v=$(num "$f" "$line")
    [[ ${v:-0} -gt 0 ]] || bad "$what: $f '${v:-}'"
  done
  trace="$work/out/$(sed -n 's/.*"trace": "\([^"]*\)".*/\1/p' <<< "$line")"
  grep -q '^# imsmc-pil calibration ticks_per_1000_insns=6400 ' "$trace" || bad "$what: calibration is not 6400 ticks per 1000 instructions"
done < <(grep '"core": ' "$report")
# The float traces come from the M4, the double ones from the M7.
[[ $(grep -c '"target": "cortex-m4", "board": "mps2-an386", "scalar": "float"' "$report") -eq 10 ]] || bad "M4 runs are not float on mps2-an386"
[[ $(grep -c '"target": "cortex-m7", "board": "mps2-an500", "scalar": "double"' "$report") -eq 10 ]] || bad "M7 runs are not double on mps2-an500"
# The report joins an evidence bundle (imsmc evidence --pil): every run re-derived as a pass.
rm -rf "$work/evidence"
if "$imsmc" evidence --cases 20 --seed 1 --pil "$work/out" --out "$work/evidence" > "$work/evidence.json"; then
  cmp -s "$report" "$work/evidence/pil-report.json" || bad "the bundle's pil-report.json is not the report"
  passes=$(grep -c '^| [a-z_]* | cortex-m[47] | .* | caught | pass |$' "$work/evidence/report.md" || true)
  [[ $passes -eq 20 ]] || bad "the bundle's target-in-the-loop table has $passes passing runs, not 20"
else
  bad "imsmc evidence --pil exited $? ($(cat "$work/evidence.json"))"
fi
if [[ $errors -ne 0 ]]; then
  echo "check_pil_report: $errors error(s); report: $report" >&2
  exit 1
fi
echo "check_pil_report: 20 runs ok, 10 fault injections caught, the evidence bundle agrees"
