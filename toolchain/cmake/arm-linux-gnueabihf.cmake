# CMake toolchain file: Trot robot firmware for 32-bit ARM (hard float) Linux boards, with
# Debian's g++-arm-linux-gnueabihf. Prepare the target libraries first: toolchain/setup-cross.sh armhf
set(CMAKE_SYSTEM_PROCESSOR arm)
set(TROT_TRIPLET arm-linux-gnueabihf)
set(TROT_DEB_ARCH armhf)
set(TROT_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/cross-common.cmake)
