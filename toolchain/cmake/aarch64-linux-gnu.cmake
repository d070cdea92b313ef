# CMake toolchain file: Trot robot firmware for 64-bit ARM Linux boards, with Debian's
# g++-aarch64-linux-gnu. Prepare the target libraries first: toolchain/setup-cross.sh arm64
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(TROT_TRIPLET aarch64-linux-gnu)
set(TROT_DEB_ARCH arm64)
set(TROT_QEMU qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/cross-common.cmake)
