#pragma once
// SIGINT (Ctrl-C) and SIGTERM (a service manager, `kill`) end a live session
// the way the runtime ending it would: the app asks the runtime to exit, the
// session runs down through STOPPING, and the trajectory and the recording are
// committed under their final names. SIGKILL cannot be caught: then the
// recording's `.partial` keeps every frame flushed before it (one per frame),
// and `--salvage` reads it back. On Windows, Ctrl-C, Ctrl-Break and closing the
// console window do the same (stop_signals_win32.cpp).

namespace handloco::xr {

// Installs the handlers (once per process; later calls change nothing).
void install_stop_signals();
// True once SIGINT or SIGTERM (Windows: a console control event) arrived.
bool stop_requested();

}  // namespace handloco::xr
