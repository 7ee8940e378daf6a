#!/usr/bin/env bash
# check_components.sh BUILD_DIR WORK_DIR: against an install of this build, a component finds
# its dependencies only when asked for and a missing one is reported by name:
#  * COMPONENTS reference with Boost unavailable fails, naming Boost;
#  * an unknown component fails, naming it;
#  * COMPONENTS proofs loads production and reference too, but not oracle.
set -euo pipefail
build_dir=$1 work=$2
rm -rf "$work"
mkdir -p "$work/project"
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cat > "$work/project/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(imsmc_components LANGUAGES CXX)
find_package(imsmc CONFIG REQUIRED COMPONENTS ${WANT})
foreach(t IN LISTS EXPECT_TARGETS)
  if(NOT TARGET imsmc::${t})
    message(FATAL_ERROR "imsmc::${t} missing")
  endif()
endforeach()
foreach(t IN LISTS EXPECT_NO_TARGETS)
  if(TARGET imsmc::${t})
    message(FATAL_ERROR "imsmc::${t} loaded but not asked for")
  endif()
endforeach()
CMAKE
n=0
configure() {  # configure EXPECTED_STATUS LOG_PATTERN CMAKE_ARG...
  local expected=$1 pattern=$2 status=0
  shift 2
  n=$((n + 1))
  cmake -S "$work/project" -B "$work/build$n" -DCMAKE_PREFIX_PATH="$work/prefix" "$@" \
        > "$work/configure$n.log" 2>&1 || status=$?
  if [[ $status -ne $expected ]] || ! grep -q "$pattern" "$work/configure$n.log"; then
    cat "$work/configure$n.log"
    echo "check_components: configure $n ($*) exit $status, expected $expected with /$pattern/" >&2
    exit 1
  fi
  echo "check_components: configure $n ($*): exit $status as expected"
}
configure 1 "needs Boost" -DWANT=reference -DCMAKE_DISABLE_FIND_PACKAGE_Boost=ON
configure 1 "unknown component 'firmware'" -DWANT=firmware
configure 0 "Configuring done" -DWANT=proofs "-DEXPECT_TARGETS=production;reference;proofs" -DEXPECT_NO_TARGETS=oracle
