# The full 1° and 2016 grids against the reference generator (~2 CPU-minutes): ctest -L slow.
add_test(NAME ball_table_full_grids
  COMMAND rvk_tests --gtest_also_run_disabled_tests --gtest_filter=BallTableSlow.*)
set_tests_properties(ball_table_full_grids PROPERTIES LABELS slow TIMEOUT 900)
