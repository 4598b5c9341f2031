# The demo runs on the built-in frame and refuses an unknown command.
if(TARGET rvk-demo AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME rvk_demo_builtin COMMAND rvk-demo --repeat 1 --out ${CMAKE_CURRENT_BINARY_DIR}/demo-out)
  add_test(NAME rvk_demo_bad_command COMMAND rvk-demo bogus-command)
  set_tests_properties(rvk_demo_bad_command PROPERTIES WILL_FAIL TRUE)
endif()
# The make-ball-table command writes a loadable table (procedural ball, B-Human's 2016 grid).
if(TARGET rvk-demo AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME rvk_demo_make_ball_table
           COMMAND rvk-demo make-ball-table --grid 2016 ${CMAKE_CURRENT_BINARY_DIR}/demo-out/procedural.rvkball)
  set_tests_properties(rvk_demo_make_ball_table PROPERTIES DEPENDS rvk_demo_builtin)
endif()
