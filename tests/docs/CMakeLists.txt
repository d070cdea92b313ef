# Docs, comments and help texts name no date of work and no commit hash (no_history.cmake), and a
# tree that breaks the rule, so the check is seen to fail where it must.
add_test(NAME docs.no_history COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/no_history.cmake)
add_test(NAME docs.history_is_caught
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/violation -DNO_ALLOW_LIST=ON
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/no_history.cmake)
set_tests_properties(docs.no_history docs.history_is_caught PROPERTIES LABELS "unit;docs")
# ctest ignores the exit status when a pass expression is set: every finding must be named, and
# the hex constants beside them must not be.
set_tests_properties(docs.history_is_caught PROPERTIES
  PASS_REGULAR_EXPRESSION "README.md:3: names a date.*README.md:4: names a date.*README.md:5: names a commit hash \\(4d2a89b\\).*docs/study.md:2: names a date.*src/filter.cpp:2: names a commit hash \\(e99f30e\\).*src/filter.cpp:5: names a date.*6 line\\(s\\) name"
  FAIL_REGULAR_EXPRESSION "0x5e1f|cbf43926|filter.cpp:[1346]:|README.md:[126]:")
