# The layering of the tree's #include lines (see check_layers.cmake), and a tree that breaks it,
# so the check is seen to fail where it must.
add_test(NAME layering.includes COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
add_test(NAME layering.violation_is_caught
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/violation -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(layering.includes layering.violation_is_caught PROPERTIES LABELS "unit;layering")
# ctest ignores the exit status when a pass expression is set: all three lines must be named.
set_tests_properties(layering.violation_is_caught PROPERTIES PASS_REGULAR_EXPRESSION
  "vision/src/leak.cpp:3: vision includes trot/motion/ of motion.*vision/src/leak.cpp:4: vision includes trot/firmware/ of firmware.*worldmodel/src/reach.cpp:2: a relative include")
