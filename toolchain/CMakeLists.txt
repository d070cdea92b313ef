# Build information (git commit, version) for every executable, regenerated on each build so
# --version never reports a stale commit.
set(version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(trot_version_gen
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${version_cpp}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/write-version.cmake
  BYPRODUCTS ${version_cpp}
  COMMENT "Stamping git commit")
add_library(trot_build_info STATIC ${version_cpp})
add_dependencies(trot_build_info trot_version_gen)
target_include_directories(trot_build_info PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# Install layout and Debian package of the firmware (cmake --build ... --target package).
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/packaging.cmake)
