# Cortex-M4F (single-precision FPU fpv4-sp-d16, hard-float ABI), e.g. QEMU's mps2-an386:
#   cmake -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m4f.cmake ...
# float is in hardware (with fused multiply-add, vfma.f32); double is emulated in software.
set(IMSMC_TARGET_CPU "cortex-m4")
set(IMSMC_TARGET_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
