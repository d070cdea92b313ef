# audio: what the microphones hear. The whistle detector (FFTW's single-precision real FFT).
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
trot_library(NAME trot_audio LAYER stage DIR ${CMAKE_CURRENT_SOURCE_DIR}
  DEPS trot_framework PRIVATE_DEPS PkgConfig::FFTW3F)
