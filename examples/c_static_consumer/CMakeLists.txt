# A C-only CMake project (no C++ enabled) linking the static library through find_package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<rvk prefix> && cmake --build build
# rvk::rvk_static carries what a C link needs besides librvk.a (libstdc++, libm, threads), so
# nothing here mentions C++.
cmake_minimum_required(VERSION 3.25)
project(rvk_c_static_consumer LANGUAGES C)
find_package(rvk 0.1 REQUIRED)
add_executable(c_static_consumer ../c_consumer/main.c)
target_link_libraries(c_static_consumer PRIVATE rvk::rvk_static)
