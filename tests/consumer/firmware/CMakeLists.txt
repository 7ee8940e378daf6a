# A firmware project: only imsmc::production (header-only C++17), configured on a machine
# without the reference's and oracle's libraries (run_consumer.sh disables their find_package).
cmake_minimum_required(VERSION 3.25)
project(imsmc_firmware_consumer LANGUAGES CXX)
find_package(imsmc 0.1 CONFIG REQUIRED COMPONENTS production)
foreach(component IN ITEMS reference proofs oracle)
  if(TARGET imsmc::${component})
    message(FATAL_ERROR "COMPONENTS production also loaded imsmc::${component}")
  endif()
endforeach()
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE imsmc::production)
set_target_properties(consumer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(consumer PRIVATE -fno-exceptions -fno-rtti)
