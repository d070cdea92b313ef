# Install layout and the Debian package (CPack DEB) of the robot firmware.
#   cmake --build --preset robot-aarch64 --target package   ->  build/robot-aarch64/trot_<version>_arm64.deb
#
# Layout (prefix /usr on the robot presets; the firmware finds its data there, see dataPath()):
#   bin/trot-firmware                      the firmware
#   share/trot/data/{fields,kickoff,robots,motions,colortables}
#   share/trot/behaviors/                  the Lua behaviours (behaviors/lua)
#   lib/systemd/system/trot.service        restarts on failure, logs to the journal
#   /etc/trot/robot.yaml, /etc/default/trot  config (dpkg conffiles)
set(packaging_dir ${CMAKE_SOURCE_DIR}/toolchain/packaging)

install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/ DESTINATION share/trot/data
        PATTERN "*.py" EXCLUDE PATTERN "README.md" EXCLUDE)
if(EXISTS ${CMAKE_SOURCE_DIR}/behaviors/lua)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/behaviors/lua/ DESTINATION share/trot/behaviors)
endif()
install(FILES ${packaging_dir}/trot.service DESTINATION lib/systemd/system)
install(FILES ${packaging_dir}/robot.yaml DESTINATION /etc/trot)
install(FILES ${packaging_dir}/default DESTINATION /etc/default RENAME trot)
install(FILES ${CMAKE_SOURCE_DIR}/toolchain/README.md DESTINATION share/doc/trot)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME trot)
set(CPACK_PACKAGE_VENDOR "Trot")
set(CPACK_PACKAGE_CONTACT "Trot team <trot@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Trot robot-soccer firmware, Lua behaviours and data")
set(CPACK_PACKAGE_DESCRIPTION
    "The Trot firmware (cognition and motion loops over a HAL), its Lua behaviours, field, robot, motion and colour-table data, config and systemd unit.")
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_STRIP_FILES ON)  # the robot gets a stripped binary (CMAKE_STRIP is the target's strip)
# Runtime libraries the firmware links (checked against its NEEDED entries by the deploy tests);
# libc 2.35 because the firmware uses the GLIBC_2.35 versions of hypot and hypotf.
# dpkg-shlibdeps cannot be used: the target's libraries are not installed in the host's dpkg
# database (toolchain/setup-cross.sh unpacks them into a sysroot folder).
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libc6 (>= 2.35), libstdc++6 (>= 12), libgcc-s1 (>= 3.0), libyaml-cpp0.7, libspdlog1.10, libfmt9, liblua5.4-0, libfftw3-single3")
set(conffiles ${CMAKE_BINARY_DIR}/packaging/conffiles)
file(WRITE ${conffiles} "/etc/trot/robot.yaml\n/etc/default/trot\n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${conffiles} ${packaging_dir}/postinst ${packaging_dir}/prerm
    ${packaging_dir}/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The version carries the git commit of the firmware inside: cpack reads it from the generated
# version.cpp when it runs (toolchain/cmake/cpack-project.cmake), so it never goes stale.
set(CPACK_TROT_BASE_VERSION ${PROJECT_VERSION})
set(CPACK_TROT_VERSION_CPP ${CMAKE_BINARY_DIR}/toolchain/version.cpp)
set(CPACK_TROT_SOURCE_DIR ${CMAKE_SOURCE_DIR})
set(CPACK_PROJECT_CONFIG_FILE ${CMAKE_SOURCE_DIR}/toolchain/cmake/cpack-project.cmake)
include(CPack)
