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
# The ball command (rvk_ball_detect of a rough candidate on any frame): on the built-in frame the
# ball (centre (129.5, 419.5), radius 40) is found from a start 10 px off with a radius 15 % small.
if(TARGET rvk-demo AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME rvk_demo_ball_command
           COMMAND rvk-demo ball demo --candidate 140,410,34 --out ${CMAKE_CURRENT_BINARY_DIR}/demo-out)
  set_tests_properties(rvk_demo_ball_command PROPERTIES
                       PASS_REGULAR_EXPRESSION "fit \\(129\\.[0-9]+, 419\\.[0-9]+, r (39|40)\\.[0-9]+\\).*accepted"
                       DEPENDS rvk_demo_builtin)
  add_test(NAME rvk_demo_ball_command_usage COMMAND rvk-demo ball demo)
  set_tests_properties(rvk_demo_ball_command_usage PROPERTIES WILL_FAIL TRUE)
endif()
