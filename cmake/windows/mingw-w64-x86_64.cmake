# Cross toolchain: Windows x64 programs from Debian (g++-mingw-w64-x86-64-posix, GCC 12;
# the posix thread model, so std::thread and std::mutex work). The `windows` preset uses it.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(triple x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${triple}-gcc-posix)
set(CMAKE_CXX_COMPILER ${triple}-g++-posix)
set(CMAKE_RC_COMPILER ${triple}-windres)
set(CMAKE_DLLTOOL ${triple}-dlltool)

# Only the MinGW sysroot and the folder of staged header-only packages
# (cmake/windows/StageHostHeaders.cmake) are searched: never /usr/include, whose glibc
# headers break a MinGW build. Programs (glslc, python3) still come from the host.
set(HANDLOCO_WINDOWS_STAGE ${CMAKE_BINARY_DIR}/host-headers CACHE PATH
  "Header-only packages copied from the host for the Windows build")
set(CMAKE_FIND_ROOT_PATH /usr/${triple} ${HANDLOCO_WINDOWS_STAGE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# Everything MinGW brings (libgcc, libstdc++, winpthread) is linked in statically, so the
# package needs no MinGW DLL on a clean Windows: only the system's own DLLs and vulkan-1.dll.
set(CMAKE_EXE_LINKER_FLAGS_INIT -static)
set(CMAKE_SHARED_LINKER_FLAGS_INIT -static)
set(CMAKE_MODULE_LINKER_FLAGS_INIT -static)
set(CMAKE_SHARED_LINKER_FLAGS_INIT "-static-libgcc -static-libstdc++ -Wl,-Bstatic,--whole-archive -lwinpthread -Wl,--no-whole-archive,-Bdynamic")

# Tests and build-time steps that run a built program run it under Wine (cmake/windows/wine-run).
set(CMAKE_CROSSCOMPILING_EMULATOR ${CMAKE_CURRENT_LIST_DIR}/wine-run)
