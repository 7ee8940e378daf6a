# Shared part of the bare-metal Arm toolchain files (cortex-m4f.cmake, cortex-m7.cmake): Debian's
# gcc-arm-none-eabi with newlib (nano) and newlib's libstdc++. The including file sets
# IMSMC_TARGET_CPU_FLAGS before including this one.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "objcopy")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "size")
# Bare metal: the compiler checks link a static library, not a program (no startup files yet).
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CMAKE_C_FLAGS_INIT "${IMSMC_TARGET_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${IMSMC_TARGET_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${IMSMC_TARGET_CPU_FLAGS}")
# nano.specs: the small newlib; nosys.specs: stub system calls (the programs make none, libm's
# errno aside); the project's own runtime provides the startup (no crt0).
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "${IMSMC_TARGET_CPU_FLAGS} --specs=nano.specs --specs=nosys.specs -nostartfiles -Wl,--gc-sections")

# Find the installed imsmc package (CMAKE_PREFIX_PATH) but never host libraries or programs.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
