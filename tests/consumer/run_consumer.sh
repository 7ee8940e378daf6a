#!/usr/bin/env bash
# run_consumer.sh BUILD_DIR CONSUMER_SRC WORK_DIR CXX CXX_FLAGS LINKER_FLAGS [CMAKE_ARG...]:
# install, then configure (with the extra CMAKE_ARGs), build and run the consumer with the given
# compiler and flags.
set -euo pipefail
build_dir=$1 consumer_src=$2 work=$3 cxx=$4 cxx_flags=${5:-} linker_flags=${6:-}
shift 6 || shift $#
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
if ! cmake -S "$consumer_src" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_EXE_LINKER_FLAGS="$linker_flags" "$@" > "$work/configure.log" 2>&1; then
  cat "$work/configure.log"
  exit 1
fi
cmake --build "$work/build" -j2 > "$work/build.log"
"$work/build/consumer"
