#!/usr/bin/env bash
# run_examples.sh BUILD_DIR WORK IMSMC REPO: installs this build into WORK/prefix, then builds the
# example firmware projects examples/cortex-m4-sector (C++) and examples/cortex-m4-block-control-c
# (C, through imsmc/production_c.h and a `--lang c` gains header) against the installed
# imsmc::production component with the Cortex-M4F toolchain file, runs each under
# qemu-system-arm -M mps2-an386 and judges its trace with `imsmc check` (exit 0, 0 mismatches).
set -euo pipefail
build=$1 work=$2 imsmc=$3 repo=$4
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
status=0
for example in cortex-m4-sector:sector:paper1-discrete cortex-m4-block-control-c:block_control:paper2-block-control; do
  IFS=: read -r dir elf spec <<< "$example"
  b="$work/$dir"
  if ! cmake -S "$repo/examples/$dir" -B "$b" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$repo/cmake/toolchains/cortex-m4f.cmake" \
         -DCMAKE_PREFIX_PATH="$work/prefix" -DIMSMC_EXE="$imsmc" > "$work/$dir.configure.log" 2>&1 ||
     ! cmake --build "$b" > "$work/$dir.build.log" 2>&1; then
    tail -n 30 "$work/$dir.configure.log" "$work/$dir.build.log" 2> /dev/null
    echo "run_examples: $dir: build failed" >&2
    status=1
    continue
  fi
  run=0
  timeout 60 qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -kernel "$b/$elf.elf" > "$work/$dir.csv" || run=$?
  if [[ $run -ne 0 ]]; then echo "run_examples: $dir: the program exited $run" >&2; status=1; continue; fi
  check=0
  "$imsmc" check --spec "$repo/oracle/specs/$spec.json" --trace "$work/$dir.csv" --scalar float --threads 1 \
    > "$work/$dir.check.json" || check=$?
  rows=$(sed -n 's/^  "rows": \([0-9]*\),$/\1/p' "$work/$dir.check.json")
  if [[ $check -ne 0 || "$rows" != 300 ]]; then
    echo "run_examples: $dir: check exit $check, rows ${rows:-?} (expected 0 and 300)" >&2
    status=1
  else
    echo "run_examples: $dir: 300 rows, $(sed -n 's/^  "match": \([0-9]*\),$/\1/p' "$work/$dir.check.json") match"
  fi
done
exit $status
