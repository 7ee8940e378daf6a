#!/usr/bin/env bash
# Imports run one way (docs/architecture.md): production and reference include no other layer,
# proofs include reference and production (the deployed gains), and each of the oracle's rooms includes only itself and the
# rooms below it. Prints every
# include that breaks the order and exits 1, or exits 0. Usage: check_layers.sh REPO
set -euo pipefail
repo=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
cd "$repo"

# Allowed `imsmc/<layer>/` prefixes per layer (top-level include paths).
declare -A layer_allows=(
  [production]="production"
  [reference]="reference"
  [proofs]="proofs reference production"
)
# Allowed oracle rooms per room: each room sees itself and the rooms below it.
declare -A room_allows=(
  [io]="io"
  [compare]="compare io"
  [deploy]="deploy compare io"
  [diff]="diff rigorous deploy compare io"
  [check]="check diff rigorous deploy compare io"
  [rigorous]="rigorous deploy compare io"
  [eval]="eval rigorous deploy compare io"
  [prove]="prove deploy compare io"
  [scenarios]="scenarios deploy compare io"
  [evidence]="evidence scenarios diff check eval rigorous prove deploy compare io"
  [cli]="cli evidence scenarios diff check eval rigorous prove deploy compare io"
)
violations=0
report() { echo "layers: $1"; violations=$((violations + 1)); }

# includes_of FILE...: "FILE<tab>imsmc/..." for every "imsmc/..." path the files include, one
# per line: one grep for all of them (a process per file made this test take seconds).
includes_of() {
  [[ $# -gt 0 ]] || return 0
  grep -EoH '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]imsmc/[^">]+' "$@" | sed -E 's/^([^:]*):.*[<"]/\1\t/' || true
}

for layer in production reference proofs; do
  mapfile -t files < <(find "$layer" -name '*.hpp' -o -name '*.cc' -o -name '*.h' | sort)
  while IFS=$'\t' read -r f inc; do
    top=${inc#imsmc/}; top=${top%%/*}
    [[ "$top" == production.hpp || "$top" == production_c.h ]] && top=production
    [[ " ${layer_allows[$layer]} " == *" $top "* ]] || report "$f includes $inc ($layer may include only: ${layer_allows[$layer]})"
  done < <(includes_of "${files[@]}")
done

# Every oracle source and header sits in a room, and includes only the rooms it may.
declare -A room_of=()
mapfile -t files < <(find oracle/include oracle/src oracle/app -name '*.hpp' -o -name '*.cc' | sort)
in_rooms=()
for f in "${files[@]}"; do
  case "$f" in
    oracle/include/imsmc/oracle/*/*) room=${f#oracle/include/imsmc/oracle/}; room=${room%%/*} ;;
    oracle/src/*/*) room=${f#oracle/src/}; room=${room%%/*} ;;
    oracle/app/*) room=cli ;;
    *) report "$f is not in a room (oracle/src/<room>/ or oracle/include/imsmc/oracle/<room>/)"; continue ;;
  esac
  [[ -n "${room_allows[$room]:-}" ]] || { report "$f is in an unknown room '$room'"; continue; }
  room_of[$f]=$room
  in_rooms+=("$f")
done
while IFS=$'\t' read -r f inc; do
  room=${room_of[$f]}
  case "$inc" in
    imsmc/oracle/*/*) to=${inc#imsmc/oracle/}; to=${to%%/*}
      [[ " ${room_allows[$room]} " == *" $to "* ]] || report "$f ($room) includes $inc (the $to room is not below $room)" ;;
    imsmc/oracle/*) report "$f includes $inc, which is in no room" ;;
  esac
done < <(includes_of "${in_rooms[@]}")

if [[ $violations -gt 0 ]]; then
  echo "layers: $violations include(s) break the one-way order (docs/architecture.md)"
  exit 1
fi
echo "layers: production, reference, proofs and the oracle's rooms include one way"
