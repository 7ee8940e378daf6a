# A downstream project: links the installed imsmc::production and imsmc::reference.
cmake_minimum_required(VERSION 3.25)
project(imsmc_consumer LANGUAGES CXX)
set(CMAKE_CXX_EXTENSIONS ON)  # float128 in the reference needs gnu++20
find_package(imsmc 0.1 CONFIG REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE imsmc::production imsmc::reference)
target_compile_features(consumer PRIVATE cxx_std_20)
