# Integration tests: whole programs against the simulator.
if(TROT_HOST_TOOLS)
  add_test(NAME integration.match_same_seed
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/match_same_seed.sh $<TARGET_FILE:trot>)
  set_tests_properties(integration.match_same_seed PROPERTIES LABELS "integration" TIMEOUT 600)
endif()
if(TROT_HOST_TOOLS)
  add_test(NAME integration.match_gc_silence
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/match_gc_silence.sh $<TARGET_FILE:trot>)
  set_tests_properties(integration.match_gc_silence PROPERTIES LABELS "integration" TIMEOUT 300)
endif()
if(TROT_HOST_TOOLS)
  add_test(NAME integration.main_job_default_match
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/main_job.sh $<TARGET_FILE:trot>)
  set_tests_properties(integration.main_job_default_match PROPERTIES LABELS "integration" TIMEOUT 900)
endif()
