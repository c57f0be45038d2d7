#pragma once
// Clean stop on SIGINT / SIGTERM for the long-running executables: the handler only sets a
// flag; main loops poll it and leave through their normal exit path, so DDS entities and
// their /dev/shm segments are released.

namespace convoy {

/// Installs the handlers (idempotent).
void install_shutdown_handlers();
/// True once SIGINT or SIGTERM arrived.
bool shutdown_requested();

}  // namespace convoy
