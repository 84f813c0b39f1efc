#pragma once
// SIGINT (Ctrl-C) and SIGTERM (a service manager, `kill`) end a live session
// the way the runtime ending it would: the app asks the runtime to exit, the
// session runs down through STOPPING, and the trajectory and the recording are
// committed under their final names. SIGKILL cannot be caught: then the
// recording's `.partial` keeps every frame flushed before it (one per frame),
// and `--salvage` reads it back.

namespace handloco::xr {

// Installs the handlers (once per process; later calls change nothing).
void install_stop_signals();
// True once SIGINT or SIGTERM arrived.
bool stop_requested();

}  // namespace handloco::xr
