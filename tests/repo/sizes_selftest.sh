#!/usr/bin/env bash
# check_sizes.sh must fail on a file of 601 lines and on a function of 101 lines (at top level
# and as a member), and pass on 600 and 100.
set -euo pipefail
checker="$(cd "$(dirname "$0")" && pwd)/check_sizes.sh"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
function_of() {  # NAME INDENT BODY_LINES
  printf '%sint %s(int x) {\n' "$2" "$1"
  for ((i = 0; i < $3; ++i)); do printf '%s  x += %d;\n' "$2" "$i"; done
  printf '%s}\n' "$2"
}
expect() {  # EXPECTED_EXIT DESCRIPTION
  local got=0
  bash "$checker" "$scratch" > "$scratch.out" 2>&1 || got=$?
  if [ "$got" != "$1" ]; then
    echo "FAIL  $2: check_sizes exited $got, expected $1"; cat "$scratch.out"; exit 1
  fi
  echo "ok    $2"
}
function_of fits "" 98 > "$scratch/a.cc"                  # 100 lines
{ echo "struct S {"; function_of member "  " 98; echo "};"; } > "$scratch/b.hpp"
expect 0 "a 100-line function and a 100-line member"
function_of too_long "" 99 > "$scratch/a.cc"              # 101 lines
expect 1 "a 101-line function"
function_of fits "" 98 > "$scratch/a.cc"
{ echo "struct S {"; function_of member "  " 99; echo "};"; } > "$scratch/b.hpp"
expect 1 "a 101-line member function"
{ echo "struct S {"; function_of member "  " 98; echo "};"; } > "$scratch/b.hpp"
for ((i = 0; i < 601; ++i)); do echo "// line $i"; done > "$scratch/c.h"
expect 1 "a 601-line file"
head -n 600 "$scratch/c.h" > "$scratch/c2.h" && mv "$scratch/c2.h" "$scratch/c.h"
expect 0 "a 600-line file"
