#!/usr/bin/env bash
# run_doc_blocks.sh [--keep] DOC.md IMSMC_EXE REPO_ROOT
#
# Docs as tests: runs every ```sh block of DOC.md, in order, with `bash -euo pipefail` in one
# scratch directory per document (a later block may use a file an earlier one wrote). In that
# directory `oracle/specs` links to the repository's specs and `build/release` to the build tree
# of IMSMC_EXE, so blocks read as a user types them at the repository root. The directory of
# IMSMC_EXE is first on PATH and the repository root is in $IMSMC_REPO.
#
# Directives, on the lines just before a block (blank lines may separate them):
#   <!-- doc-test: skip: REASON; equivalent: WHAT RUNS INSTEAD -->   not run (both parts required)
#   <!-- doc-test: exit N -->                                        expected exit code (default 0)
#   <!-- doc-test: creates F1 DIR/ ... -->                           must exist afterwards
# `--cases N` in a block becomes `--cases $IMSMC_DOC_CASES` (default 64). Each block is killed
# after $IMSMC_DOC_TIMEOUT seconds (default 600). Prints one verdict line per block
# ("DOC:LINE: block K: ok|FAIL|skip|ERROR ...") and exits 0 only if no block failed.
set -euo pipefail

keep=0
if [[ "${1:-}" == "--keep" ]]; then keep=1; shift; fi
if [[ $# -ne 3 ]]; then
  echo "usage: $0 [--keep] DOC.md IMSMC_EXE REPO_ROOT" >&2
  exit 2
fi
doc=$1
exe=$(realpath "$2")
repo=$(realpath "$3")
cases=${IMSMC_DOC_CASES:-64}
block_timeout=${IMSMC_DOC_TIMEOUT:-600}
name=$(basename "$doc")

scratch=$(mktemp -d "${TMPDIR:-/tmp}/imsmc-doc-${name%.md}.XXXXXX")
if [[ $keep -eq 0 ]]; then trap 'rm -rf "$scratch"' EXIT; fi
mkdir -p "$scratch/work/oracle" "$scratch/work/build"
ln -s "$repo/oracle/specs" "$scratch/work/oracle/specs"
# IMSMC_EXE is BUILD/oracle/imsmc: the build tree is two levels up.
ln -s "$(dirname "$(dirname "$exe")")" "$scratch/work/build/release"

failures=0 block=0

verdict() {  # verdict LINE WORD [DETAIL]
  echo "$name:$1: block $block: $2${3:+ ($3)}"
}

# Prints the last lines of a block's output after a failure.
show_output() {
  echo "----- block $block: stdout+stderr (last 40 lines) -----"
  tail -n 40 "$scratch/out.$block"
  echo "-----"
}

block_failed() {  # block_failed LINE DETAIL [show]: a FAIL verdict, with the output if asked
  verdict "$1" FAIL "$2"
  if [[ "${3:-}" == show ]]; then show_output; fi
  failures=$((failures + 1))
}

# Runs block $block (its text in $scratch/block.$block.sh), judged against the directives.
run_block() {
  local line=$1 expected_exit=$2 creates=$3
  local status=0
  (cd "$scratch/work" &&
   PATH="$(dirname "$exe"):$PATH" IMSMC_REPO="$repo" \
     timeout "$block_timeout" bash -euo pipefail "$scratch/block.$block.sh" \
     < /dev/null > "$scratch/out.$block" 2>&1) || status=$?
  if [[ $status -eq 124 ]]; then block_failed "$line" "timed out after $block_timeout s" show; return; fi
  if [[ $status -ne $expected_exit ]]; then
    block_failed "$line" "exit $status, expected $expected_exit" show
    return
  fi
  local missing=() f
  for f in $creates; do
    if [[ "$f" == */ ]]; then
      [[ -d "$scratch/work/$f" ]] || missing+=("$f")
    else
      [[ -e "$scratch/work/$f" ]] || missing+=("$f")
    fi
  done
  if [[ ${#missing[@]} -gt 0 ]]; then block_failed "$line" "exit $status, but missing: ${missing[*]}"; return; fi
  verdict "$line" ok "exit $status${creates:+, created $creates}"
}

# Parser state: pending directives, and whether we are inside a fence (and which kind).
skip="" skip_error="" expected_exit=0 creates="" pending=0 pending_line=0
in_fence="" fence_line=0 lineno=0
reset_directives() { skip="" skip_error="" expected_exit=0 creates="" pending=0; }

directive_error() {  # directive_error LINE MESSAGE (an error outside any block)
  echo "$name:$1: ERROR ($2)"
  failures=$((failures + 1))
}

parse_directive() {  # parse_directive LINE TEXT (TEXT without the comment markers)
  local line=$1 text=$2
  pending=1 pending_line=$line
  case "$text" in
    skip:*)
      local rest=${text#skip:} reason equivalent
      reason=${rest%%; equivalent:*}
      reason=$(echo "$reason" | sed 's/^ *//; s/ *$//')
      if [[ "$rest" == *"; equivalent:"* ]]; then
        equivalent=$(echo "${rest#*; equivalent:}" | sed 's/^ *//; s/ *$//')
      else
        equivalent=""
      fi
      if [[ -z "$reason" ]]; then skip_error="skip without a reason"
      elif [[ -z "$equivalent" ]]; then skip_error="skip without '; equivalent: ...'"
      else skip="$reason; equivalent: $equivalent"; fi ;;
    exit\ *)
      expected_exit=${text#exit }
      if ! [[ "$expected_exit" =~ ^[0-9]+$ ]]; then skip_error="exit needs a number, got '$expected_exit'"; fi ;;
    creates\ *)
      creates="${creates:+$creates }${text#creates }" ;;
    *)
      skip_error="unknown directive '$text'" ;;
  esac
}

while IFS= read -r text || [[ -n "$text" ]]; do
  lineno=$((lineno + 1))
  if [[ -n "$in_fence" ]]; then
    if [[ "$text" =~ ^\`\`\`[[:space:]]*$ ]]; then
      if [[ "$in_fence" == sh ]]; then
        if [[ -n "$skip_error" ]]; then
          verdict "$fence_line" ERROR "$skip_error"
          failures=$((failures + 1))
        elif [[ -n "$skip" ]]; then verdict "$fence_line" skip "$skip"
        else run_block "$fence_line" "$expected_exit" "$creates"; fi
        reset_directives
      fi
      in_fence=""
    elif [[ "$in_fence" == sh ]]; then
      # "with small --cases": any `--cases N` becomes the runner's case count.
      echo "$text" | sed -E "s/--cases[ =][0-9]+/--cases $cases/g" >> "$scratch/block.$block.sh"
    fi
    continue
  fi
  if [[ "$text" =~ ^\`\`\`(.*)$ ]]; then
    tag=$(echo "${BASH_REMATCH[1]}" | sed 's/^ *//; s/ *$//')
    fence_line=$lineno
    if [[ "$tag" == sh ]]; then
      in_fence=sh
      block=$((block + 1))
      : > "$scratch/block.$block.sh"
    else
      in_fence=other
      if [[ $pending -eq 1 ]]; then
        directive_error "$pending_line" "doc-test directive before a \`\`\`$tag block"
        reset_directives
      fi
    fi
  elif [[ "$text" =~ ^\<\!--[[:space:]]*doc-test:[[:space:]]*(.*[^[:space:]])[[:space:]]*--\>[[:space:]]*$ ]]; then
    parse_directive "$lineno" "${BASH_REMATCH[1]}"
  elif [[ "$text" == *doc-test:* ]]; then
    directive_error "$lineno" "malformed doc-test directive (one per line: <!-- doc-test: ... -->)"
  elif [[ -n "${text// /}" && $pending -eq 1 ]]; then
    directive_error "$pending_line" "doc-test directive not followed by a \`\`\`sh block"
    reset_directives
  fi
done < "$doc"

if [[ -n "$in_fence" ]]; then directive_error "$fence_line" "unterminated code fence"; fi
if [[ $pending -eq 1 ]]; then directive_error "$pending_line" "doc-test directive at the end of the file"; fi
echo "$name: $block blocks, $failures failed$([[ $keep -eq 1 ]] && echo ", scratch kept in $scratch")"
[[ $failures -eq 0 ]]
