#include "ui/window/bundled_resources.hpp"

#include <QtGlobal>

// Q_INIT_RESOURCE must be used outside any namespace.
static void init_resources_once() { Q_INIT_RESOURCE(resources); }

namespace smarm::ui {

void register_bundled_resources() {
  static const bool done = (init_resources_once(), true);
  (void)done;
}

}  // namespace smarm::ui
