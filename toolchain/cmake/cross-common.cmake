# Shared part of the Debian cross toolchain files (aarch64-linux-gnu.cmake, arm-linux-gnueabihf.cmake).
# The including file sets TROT_TRIPLET (GNU triplet), TROT_DEB_ARCH (Debian architecture),
# TROT_QEMU (qemu-user program) and CMAKE_SYSTEM_PROCESSOR.
#
# Compilers: Debian's g++-<triplet>, whose C library and libstdc++ live in /usr/<triplet>.
# Other target libraries: the sysroot folder toolchain/setup-cross.sh unpacks from Debian's
# <arch> packages (default <repo>/build/sysroot-<arch>; set TROT_SYSROOT to move it), in Debian's
# multiarch layout (usr/lib/<triplet>, usr/include).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_LIBRARY_ARCHITECTURE ${TROT_TRIPLET})

find_program(CMAKE_C_COMPILER ${TROT_TRIPLET}-gcc REQUIRED)
find_program(CMAKE_CXX_COMPILER ${TROT_TRIPLET}-g++ REQUIRED)

if(NOT TROT_SYSROOT)
  if(DEFINED ENV{TROT_SYSROOT})
    set(TROT_SYSROOT $ENV{TROT_SYSROOT})
  else()
    get_filename_component(TROT_SYSROOT "${CMAKE_CURRENT_LIST_DIR}/../../build/sysroot-${TROT_DEB_ARCH}" ABSOLUTE)
  endif()
endif()
set(TROT_SYSROOT "${TROT_SYSROOT}" CACHE PATH "target library folder made by toolchain/setup-cross.sh")
if(NOT EXISTS "${TROT_SYSROOT}/.trot-sysroot")
  message(FATAL_ERROR "No ${TROT_DEB_ARCH} sysroot at ${TROT_SYSROOT}: run toolchain/setup-cross.sh ${TROT_DEB_ARCH}")
endif()
# The toolchain file is read again for try_compile projects; pass the location along.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES TROT_SYSROOT)

# Search the target folders only for libraries, headers and packages; host programs from the host.
set(CMAKE_FIND_ROOT_PATH "${TROT_SYSROOT}" "/usr/${TROT_TRIPLET}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# pkg-config (Lua) reads the target's .pc files, and prefixes their paths with the sysroot.
set(ENV{PKG_CONFIG_LIBDIR} "${TROT_SYSROOT}/usr/lib/${TROT_TRIPLET}/pkgconfig:${TROT_SYSROOT}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${TROT_SYSROOT}")
set(ENV{PKG_CONFIG_PATH} "")

# Debian's multiarch include folder (e.g. lua5.4-deb-multiarch.h), which the cross compiler
# searches on the host's root but not in the sysroot.
set(CMAKE_CXX_STANDARD_INCLUDE_DIRECTORIES "${TROT_SYSROOT}/usr/include/${TROT_TRIPLET}")

# Shared libraries in the sysroot name their own dependencies (libspdlog -> libfmt): let the
# linker find those there too.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,-rpath-link,${TROT_SYSROOT}/usr/lib/${TROT_TRIPLET}")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "-Wl,-rpath-link,${TROT_SYSROOT}/usr/lib/${TROT_TRIPLET}")

# Target programs (unit tests, gtest discovery) run on the host under qemu-user: the C library
# from the cross compiler's folder, the other libraries from the sysroot.
find_program(TROT_QEMU_PROGRAM ${TROT_QEMU})
if(TROT_QEMU_PROGRAM)
  set(CMAKE_CROSSCOMPILING_EMULATOR
      ${TROT_QEMU_PROGRAM} -L /usr/${TROT_TRIPLET} -E LD_LIBRARY_PATH=${TROT_SYSROOT}/usr/lib/${TROT_TRIPLET})
else()
  message(WARNING "${TROT_QEMU} not found (Debian package qemu-user): target tests cannot run on this host")
endif()

# Packaging (CPack DEB) for the target architecture.
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${TROT_DEB_ARCH})
