#!/usr/bin/env bash
# Sizes a reader can hold (docs/architecture.md): no C/C++ source file over 600 lines and no
# function over 100 lines, tests included. A function is found by its layout (the project's
# two-space style): a line at indentation 0 or 2 that has a parameter list and ends in "{",
# up to the next "}" at the same indentation; control statements, namespaces and types are not
# functions (a class body is not measured, its member functions are).
# Usage: check_sizes.sh ROOT   (exit 0 clean, 1 with one line per violation)
set -euo pipefail
root=${1:?usage: check_sizes.sh ROOT}
cd "$root"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -co --exclude-standard -- '*.cc' '*.cpp' '*.hpp' '*.h' | while read -r f; do [ -f "$f" ] && echo "$f"; done)
else
  mapfile -t files < <(find . -path ./build -prune -o \( -name '*.cc' -o -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print | sed 's|^\./||')
fi
max_file=${IMSMC_MAX_FILE_LINES:-600}
max_function=${IMSMC_MAX_FUNCTION_LINES:-100}
status=0
checked=()
for f in "${files[@]}"; do
  case "$f" in build/*|*/build/*) continue ;; esac
  checked+=("$f")
done
# One wc and one awk for all the files (a process per file made this test take seconds).
if [ "${#checked[@]}" -gt 0 ]; then
  while read -r lines f; do
    [ "$f" = total ] && [ "${#checked[@]}" -gt 1 ] && continue
    if [ "$lines" -gt "$max_file" ]; then
      echo "FAIL  $f: $lines lines (at most $max_file)"
      status=1
    fi
  done < <(wc -l -- "${checked[@]}")
  awk -v max="$max_function" '
    function starts_function(line,   head) {
      if (line !~ /^(  )?[^ \t\/#}].*\{[ \t]*$/) return 0
      if (line !~ /\(/) return 0
      if (line ~ /^[ \t]*(namespace|struct|class|enum|union|extern|if|for|while|switch|else|do|return|case)[ (\t{]/) return 0
      head = line; sub(/\(.*/, "", head)
      if (head ~ /=/) return 0
      return 1
    }
    FNR == 1 { open = 0 }
    open == 0 && starts_function($0) {
      match($0, /^ */); indent = RLENGTH; start = FNR; name = $0; open = 1; next
    }
    open == 1 {
      closing = sprintf("^%" indent "s}", "")
      if (indent == 0) closing = "^}"
      if ($0 ~ closing) {
        n = FNR - start + 1
        if (n > max) { gsub(/^ +/, "", name); printf "FAIL  %s:%d: function of %d lines (at most %d): %s\n", FILENAME, start, n, max, substr(name, 1, 80); bad = 1 }
        open = 0
      }
    }
    END { exit bad }' "${checked[@]}" || status=1
fi
echo "check_sizes: ${#files[@]} files, limits $max_file lines a file, $max_function a function"
exit $status
