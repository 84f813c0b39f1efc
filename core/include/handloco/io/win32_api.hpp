#pragma once
// <windows.h> the one way the project includes it (Windows builds only): without the rarely
// used APIs (WIN32_LEAN_AND_MEAN) and without the min/max macros, which would break
// std::min/std::max (NOMINMAX; MinGW's libstdc++ already defines it, hence the guards).

#ifndef _WIN32
#error "handloco/io/win32_api.hpp is for the Windows build only"
#endif

#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#ifndef NOMINMAX
#define NOMINMAX
#endif
#include <windows.h>
