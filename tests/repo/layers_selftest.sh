#!/usr/bin/env bash
# Self-test of check_layers.sh: on a copy of the sources with two includes that run the wrong
# way (production -> reference, io room -> cli room) it must exit 1 and name both; on the
# unmodified copy it must pass. Usage: layers_selftest.sh REPO
set -euo pipefail
repo=$1
copy=$(mktemp -d "${TMPDIR:-/tmp}/imsmc-layers.XXXXXX")
trap 'rm -rf "$copy"' EXIT
cp -r "$repo/production" "$repo/reference" "$repo/proofs" "$repo/oracle" "$copy/"
bash "$repo/tests/repo/check_layers.sh" "$copy" >/dev/null || { echo "layers self-test: the clean copy fails"; exit 1; }
echo '#include "imsmc/reference/scalar.hpp"' >>"$copy/production/include/imsmc/production/status.hpp"
echo '#include "imsmc/oracle/cli/commands.hpp"' >>"$copy/oracle/src/io/text.cc"
status=0
bash "$repo/tests/repo/check_layers.sh" "$copy" >"$copy/log" || status=$?
[[ $status -eq 1 ]] || { echo "layers self-test: exit $status on two bad includes, expected 1"; cat "$copy/log"; exit 1; }
grep -q "production/status.hpp includes imsmc/reference/scalar.hpp" "$copy/log" &&
  grep -q "oracle/src/io/text.cc (io) includes imsmc/oracle/cli/commands.hpp" "$copy/log" ||
  { echo "layers self-test: a bad include was not named"; cat "$copy/log"; exit 1; }
echo "layers self-test: ok"
