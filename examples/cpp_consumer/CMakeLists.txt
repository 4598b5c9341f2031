# A C++ consumer of an installed rvk through find_package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<rvk prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(rvk_cpp_consumer LANGUAGES CXX)
find_package(rvk 0.1 REQUIRED)
add_executable(cpp_consumer main.cc)
target_link_libraries(cpp_consumer PRIVATE rvk::rvk)
add_executable(cpp_consumer_static main.cc)
target_link_libraries(cpp_consumer_static PRIVATE rvk::rvk_static)
