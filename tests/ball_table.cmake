# The full 1° grid (B-Human's texture, exactly 4604 patterns) with the fast generator: in every
# run. The full 1° and 2016 grids against the straightforward reference generator (~2
# CPU-minutes): label "slow", run with `ctest -L slow` (scripts/test.sh leaves it out).
if(NOT CMAKE_CROSSCOMPILING)  # (46 M rotations: minutes under emulation)
add_test(NAME ball_table_full_grid_4604
  COMMAND rvk_tests --gtest_also_run_disabled_tests --gtest_filter=BallTableSlow.DISABLED_FullGrid4604)
set_tests_properties(ball_table_full_grid_4604 PROPERTIES TIMEOUT 900)
endif()
add_test(NAME ball_table_full_grids_vs_reference
  COMMAND rvk_tests --gtest_also_run_disabled_tests --gtest_filter=BallTableSlow.DISABLED_FullGridsEqualReference)
set_tests_properties(ball_table_full_grids_vs_reference PROPERTIES LABELS slow TIMEOUT 1800)
