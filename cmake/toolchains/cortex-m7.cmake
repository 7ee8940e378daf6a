# Cortex-M7 with the double-precision FPU fpv5-d16 (hard-float ABI), e.g. QEMU's mps2-an500:
#   cmake -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m7.cmake ...
# float and double are in hardware, both with fused multiply-add (vfma.f32, vfma.f64).
set(IMSMC_TARGET_CPU "cortex-m7")
set(IMSMC_TARGET_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
