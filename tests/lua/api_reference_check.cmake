# Fails when behaviors/API.md differs from what `trot behave --api` generates.
execute_process(COMMAND ${GEN} --api OUTPUT_VARIABLE generated RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "generator failed: ${rc}")
endif()
file(READ ${DOC} kept)
if(NOT generated STREQUAL kept)
  message(FATAL_ERROR "behaviors/API.md is stale: regenerate with `trot behave --api > behaviors/API.md`")
endif()
