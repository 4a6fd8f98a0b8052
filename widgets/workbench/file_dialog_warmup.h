#pragma once

namespace hexafly {

/// Pays, once per process and before the event loop runs, what Qt's own file dialog costs the
/// first time it opens (its icon provider, file-system model and style: ~130 ms on Xvfb against
/// ~10 ms for every later dialog), so that the first File ▸ Open does not freeze the interface.
/// The dialog is laid out and shown off-screen (Qt::WA_DontShowOnScreen) and destroyed.
void warmUpFileDialogs();

}  // namespace hexafly
