# The thread-safety stress program (tests/stress): run in every build, and under TSan in CI.
add_executable(rvk_stress stress/stress_main.cc stress/stress_jobs.cc)
target_link_libraries(rvk_stress PRIVATE rvk_internal Threads::Threads)
if(CMAKE_CROSSCOMPILING)
  add_test(NAME stress_threads COMMAND rvk_stress 4 6)  # (under qemu: fewer rounds)
else()
  add_test(NAME stress_threads COMMAND rvk_stress 6 20)
endif()
