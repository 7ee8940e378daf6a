# imsmc_firmware(NAME SOURCE LIBRARY GAINS_HEADER SPEC [DESIGN_ARGS...]): the bare-metal program
# NAME.elf for the MPS2-AN386 board (Cortex-M4F) of the example firmware projects (examples/*):
# SOURCE with this runtime's startup and semihosting, linked with the installed LIBRARY
# (imsmc::production or imsmc::production_c), and the float gains header GAINS_HEADER (in the
# build folder, namespace or prefix fw::gains) that `imsmc design --emit-header` writes at
# configure time from the design spec IMSMC_SPEC (cache, default SPEC; DESIGN_ARGS are passed on,
# e.g. `--lang c`). Needs IMSMC_PIL_RUNTIME_DIR (this folder) and IMSMC_EXE (the host imsmc).
find_package(imsmc 0.1 CONFIG REQUIRED COMPONENTS production)

function(imsmc_firmware name source library gains_header spec)
  set(IMSMC_SPEC ${spec} CACHE FILEPATH "the design spec")
  if(NOT IMSMC_EXE)
    message(FATAL_ERROR "set -DIMSMC_EXE=<path of imsmc> (it writes the gains header)")
  endif()
  execute_process(COMMAND ${IMSMC_EXE} design ${IMSMC_SPEC} --emit-header ${CMAKE_CURRENT_BINARY_DIR}/${gains_header}
                          --scalar float --header-namespace fw::gains ${ARGN}
                  OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${IMSMC_SPEC})

  add_executable(${name} ${source} ${IMSMC_PIL_RUNTIME_DIR}/startup.c ${IMSMC_PIL_RUNTIME_DIR}/pil_runtime.c)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
                                           C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${IMSMC_PIL_RUNTIME_DIR})
  target_compile_options(${name} PRIVATE -O2 -Wall -Wextra -Wpedantic -Werror)
  target_link_options(${name} PRIVATE -T${IMSMC_PIL_RUNTIME_DIR}/mps2-an386.ld -L${IMSMC_PIL_RUNTIME_DIR})
  target_link_libraries(${name} PRIVATE ${library} m)
endfunction()
