# The RVK_ISA environment variable is read once per process: check it in fresh processes.
foreach(isa portable ssse3 avx2 avx512 bogus)
  add_test(NAME env_rvk_isa_${isa}
           COMMAND rvk_tests --gtest_filter=CoreApi.EnvironmentRestriction:CoreApi.RestrictionSelectsTheWidestAllowedPath)
  set_tests_properties(env_rvk_isa_${isa} PROPERTIES ENVIRONMENT "RVK_ISA=${isa}")
endforeach()
