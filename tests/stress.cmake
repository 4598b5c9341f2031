# The thread-safety stress program (tests/stress): run in every build, and under TSan in CI.
add_executable(rvk_stress stress/stress_main.cc stress/stress_jobs.cc)
target_link_libraries(rvk_stress PRIVATE rvk_internal Threads::Threads)
# Not under emulation: qemu-user serialises the threads (and the TSan stage runs it natively).
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME stress_threads COMMAND rvk_stress 6 20)
endif()
