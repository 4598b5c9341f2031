# Embedding rvk with add_subdirectory (a robot framework that vendors the source tree):
#   cmake -S . -B build -DRVK_SOURCE_DIR=<rvk checkout> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(rvk_subdirectory_consumer LANGUAGES C CXX)
set(RVK_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH "rvk source tree")
set(RVK_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(RVK_BUILD_BENCHMARKS OFF CACHE BOOL "" FORCE)
set(RVK_BUILD_TOOLS OFF CACHE BOOL "" FORCE)
add_subdirectory(${RVK_SOURCE_DIR} rvk)
add_executable(subdirectory_consumer ../cpp_consumer/main.cc)
target_link_libraries(subdirectory_consumer PRIVATE rvk::rvk_static)
