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
# Hardware in the loop: the real trot-firmware binary over the bridge against `trot match`.
if(TROT_HOST_TOOLS)
  foreach(hil match robot_lost failures)
    add_test(NAME hil.${hil}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_${hil}.sh $<TARGET_FILE:trot> $<TARGET_FILE:trot-firmware>)
    set_tests_properties(hil.${hil} PROPERTIES LABELS "integration;hil" TIMEOUT 300)
  endforeach()
endif()
if(TROT_HOST_TOOLS)
  add_test(NAME integration.experiment_localization
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiment_localization.sh $<TARGET_FILE:trot>)
  set_tests_properties(integration.experiment_localization PROPERTIES LABELS "integration" TIMEOUT 300)
endif()
