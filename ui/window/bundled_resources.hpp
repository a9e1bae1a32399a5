// The files compiled into the window's library (resources/resources.qrc): the help, the
// lessons, the icon.
#pragma once

namespace smarm::ui {

/// Registers the bundled files (once; later calls do nothing). A static library's resources
/// are not registered by linking it: whatever reads `:/help/…` or `:/lessons/…` calls this
/// first.
void register_bundled_resources();

}  // namespace smarm::ui
