# worldmodel: self-localisation (particle filter), ball tracking, the team's ball, team messages.
trot_library(NAME trot_worldmodel LAYER stage DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS trot_framework Eigen3::Eigen PRIVATE_DEPS spdlog::spdlog fmt::fmt)
# The particle weighting loops are written for the vectoriser: -fopenmp-simd honours their
# `omp simd` (no OpenMP runtime), and without errno and trapping-math their sqrt and selects need
# no branches. No value changes with them except the fit's sum, which the vector loop adds in a
# different order.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/particle_weighting.cpp
  PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;-fno-trapping-math")
