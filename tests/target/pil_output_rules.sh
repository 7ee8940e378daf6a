#!/usr/bin/env bash
# pil_output_rules.sh PIL WORK IMSMC MOTOR_CHECK: scripts/pil's output rules (docs/cli.md,
# "Output files"): a directory without the .imsmc-output marker, a file and a link are refused
# with exit 2 before any build, and left untouched.
set -euo pipefail
pil=$1 work=$2 imsmc=$3 motor_check=$4
rm -rf "$work"
mkdir -p "$work/foreign"
echo "keep me" > "$work/foreign/notes.txt"
echo "a file" > "$work/file"
ln -s "$work/foreign" "$work/link"
errors=0
for target in foreign file link; do
  status=0
  "$pil" --target cortex-m4 --out "$work/$target" --build "$work/build" --imsmc "$imsmc" \
    --motor-check "$motor_check" 2> "$work/$target.err" || status=$?
  if [[ $status -ne 2 ]]; then echo "pil_output_rules: --out $target: exit $status, expected 2" >&2; errors=$((errors + 1)); fi
  grep -q output_exists "$work/$target.err" || { echo "pil_output_rules: --out $target: no output_exists" >&2; errors=$((errors + 1)); }
done
[[ $(cat "$work/foreign/notes.txt") == "keep me" && $(cat "$work/file") == "a file" && -L "$work/link" ]] ||
  { echo "pil_output_rules: a refused output was changed" >&2; errors=$((errors + 1)); }
[[ ! -e "$work/build" ]] || { echo "pil_output_rules: built before refusing" >&2; errors=$((errors + 1)); }
ls -a "$work" | grep -q '\.pil\.' && { echo "pil_output_rules: staging left behind" >&2; errors=$((errors + 1)); }
# --target is checked too.
status=0
"$pil" --target cortex-m3 --out "$work/x" 2> /dev/null || status=$?
[[ $status -eq 2 ]] || { echo "pil_output_rules: --target cortex-m3: exit $status" >&2; errors=$((errors + 1)); }
[[ $errors -eq 0 ]] && echo "pil_output_rules: ok"
