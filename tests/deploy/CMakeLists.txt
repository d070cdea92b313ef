# Deploy tests (toolchain owner): robot builds only, since they deploy the target package to a
# stand-in robot and run the target firmware there under qemu. They need the host `trot` CLI
# (TROT_HOST_BIN, default build/host/bin) and the package (cmake --build ... --target package);
# toolchain/cross-test.sh runs them after making it: ctest -L deploy.
if(CMAKE_CROSSCOMPILING)
  set(TROT_HOST_BIN "${CMAKE_SOURCE_DIR}/build/host/bin" CACHE PATH "folder of the host-built trot CLI")
  add_test(NAME deploy.stand_in_robot
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deploy_test.sh ${TROT_HOST_BIN}/trot ${CMAKE_BINARY_DIR}
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CROSSCOMPILING_EMULATOR})
  set_tests_properties(deploy.stand_in_robot PROPERTIES LABELS "deploy" TIMEOUT 600 RUN_SERIAL ON)
endif()
