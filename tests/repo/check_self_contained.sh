#!/usr/bin/env bash
# The repository explains itself: no file may point at documents outside it, and every equation
# tag it cites must have a heading in docs/equations.md.
#
# usage: check_self_contained.sh [REPO_ROOT]     (default: two levels above this script)
#
# Fails (exit 1), listing file:line, on
#   1. references to the outside specification: "formulas.md", "../shared", "shared/spec",
#      "shared/data", and the outside spec files architecture.md / toolchain.md / style.md;
#   2. item numbers of that specification ("item 4", "items 2-3", "item-3"), which mean nothing here;
#   3. tracker issue citations: "issue 7", "Issue #6", "issues 3", and "#12"-style numbers
#      (1-4 digits, not part of a word, a hex colour or an HTML entity);
#   4. a tag "[P1 ...]" / "[P2 ...]" cited anywhere that is not the tag of a heading of
#      docs/equations.md ("## [P1 (39)] ...").
# Files are those of `git ls-files` (tracked plus untracked, not ignored); outside a git checkout
# every regular file below REPO_ROOT except build/, evidence/, out/ and .git/. Binary files are
# skipped (grep -I).
set -u

root=${1:-"$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"}
cd "$root" || { echo "check_self_contained: cannot enter $root" >&2; exit 2; }
self=tests/repo/check_self_contained.sh

# TEMPORARY exemptions: files being rewritten elsewhere at the time this guard was added. Their
# remaining hits are still printed (as "exempt"), but do not fail the test. Empty this list
# once they are swept; do not add to it.
temporary_exempt=()

is_temporarily_exempt() {
  local f=$1 pattern
  for pattern in "${temporary_exempt[@]}"; do
    # shellcheck disable=SC2053  # the pattern is a glob on purpose
    [[ $f == $pattern ]] && return 0
  done
  return 1
}

list_files() {
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files --cached --others --exclude-standard
  else
    find . -type f -not -path './.git/*' -not -path './build/*' -not -path './evidence/*' \
      -not -path './out/*' | sed 's|^\./||'
  fi
}

mapfile -t files < <(list_files | grep -v -x -F "$self" | while IFS= read -r f; do
  [[ -f $f ]] && printf '%s\n' "$f"
done)
if [[ ${#files[@]} -eq 0 ]]; then
  echo "check_self_contained: no files found under $root" >&2
  exit 2
fi

failures=0
exempted=0
# report KIND: reads grep -n -H output ("file:line:text") on stdin.
report() {
  local kind=$1 line file
  while IFS= read -r line; do
    file=${line%%:*}
    if is_temporarily_exempt "$file"; then
      printf 'exempt (TEMPORARY)  %s: %s\n' "$kind" "$line"
      exempted=$((exempted + 1))
    else
      printf 'FAIL  %s: %s\n' "$kind" "$line"
      failures=$((failures + 1))
    fi
  done
}

scan() {  # scan KIND ERE
  report "$1" < <(printf '%s\0' "${files[@]}" | xargs -0 grep -I -n -H -E -e "$2" -- 2>/dev/null)
}

scan "outside spec" 'formulas\.md|\.\./shared|shared/spec|shared/data|(^|[^[:alnum:]_/-])(architecture|toolchain|style)\.md'
scan "spec item number" '(^|[^[:alnum:]_])[Ii]tems?[ -][0-9]+'
scan "tracker issue" '(^|[^[:alnum:]_])[Ii]ssues? #?[0-9]+|(^|[^[:alnum:]_&])#[0-9]{1,4}($|[^[:alnum:]_])'

# Tags: every cited [P1 ...] / [P2 ...] must be the tag of a heading of docs/equations.md.
guide=docs/equations.md
if [[ ! -f $guide ]]; then
  echo "FAIL  tags: $guide is missing"
  failures=$((failures + 1))
else
  declare -A known=()
  while IFS= read -r tag; do
    known[$tag]=1
  done < <(grep -E '^#+ \[P[12] [^]]*\]' "$guide" | sed -E 's/^#+ (\[P[12] [^]]*\]).*/\1/')
  while IFS= read -r hit; do
    # hit = file:line:[tag]
    tag=${hit#*:}
    tag=${tag#*:}
    if [[ -z ${known[$tag]+x} ]]; then
      printf 'FAIL  unknown tag (no heading in %s): %s\n' "$guide" "$hit"
      failures=$((failures + 1))
    fi
  done < <(printf '%s\0' "${files[@]}" | xargs -0 grep -I -n -H -o -E '\[P[12] [^]]*\]' -- 2>/dev/null)
fi

echo "check_self_contained: ${#files[@]} files, $failures failure(s), $exempted temporarily exempt hit(s)"
[[ $failures -eq 0 ]]
