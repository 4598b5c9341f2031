# The test binary on emulated robot CPUs (qemu-user): core2duo ~ NAO V5 (SSSE3 only), Denverton ~
# NAO V6 (SSE4.2, no AVX). There the library must select ssse3 and no instruction may be illegal.
# Under emulation: every per-ISA test (Isa/...), the ABI and bad-input tests; the exhaustive
# sweeps and the portable-only ball tests run natively (they hold no SSSE3 code).
find_program(QEMU_X86_64 qemu-x86_64)
if(QEMU_X86_64 AND RVK_X86 AND RVK_HAVE_SSSE3)
  foreach(cpu core2duo Denverton)
    add_test(NAME emulated_${cpu}
             COMMAND ${QEMU_X86_64} -cpu ${cpu} $<TARGET_FILE:rvk_tests>
                     --gtest_filter=Isa/*:CoreApi.*:*BadInput*:*Api.*:-*Exhaustive*:*DeathTest*:*BallTable*:*BallCheck*)
    set_tests_properties(emulated_${cpu} PROPERTIES ENVIRONMENT "RVK_EXPECT_BEST_ISA=ssse3" TIMEOUT 1500)
  endforeach()
endif()
