// The stop signals on Windows: a console control handler for Ctrl-C, Ctrl-Break and the
// console window closing (stop_signals_posix.cpp is the POSIX twin; SIGTERM has no Windows
// counterpart a service manager sends, CTRL_CLOSE_EVENT is the nearest).
//
// Windows runs the handler on a thread of its own. For Ctrl-C and Ctrl-Break, returning
// TRUE lets the process go on, and the frame loop ends the session. For a closing console,
// Windows ends the process as soon as the handler returns (and after about 5 s regardless),
// so the handler waits there: the frame loop meanwhile ends the session and commits the
// outputs, and the process's exit takes this thread with it.

#include "stop_signals.hpp"

#include "handloco/io/win32_api.hpp"

#include <atomic>

namespace handloco::xr {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

BOOL WINAPI on_console_event(DWORD event) {
  switch (event) {
    case CTRL_C_EVENT:
    case CTRL_BREAK_EVENT:
      g_stop = true;
      return TRUE;
    case CTRL_CLOSE_EVENT:
    case CTRL_LOGOFF_EVENT:
    case CTRL_SHUTDOWN_EVENT:
      g_stop = true;
      Sleep(5000);  // Windows' own limit: the loop has until then to commit
      return TRUE;
    default:
      return FALSE;
  }
}

}  // namespace

void install_stop_signals() {
  static const bool installed = SetConsoleCtrlHandler(on_console_event, TRUE) != 0;
  (void)installed;
}

bool stop_requested() { return g_stop; }

}  // namespace handloco::xr
