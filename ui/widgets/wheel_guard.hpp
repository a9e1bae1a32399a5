// The mouse wheel scrolls a panel; it changes a setting only in the control that has the
// keyboard focus. Without this, one notch while scrolling the Controls tab over the
// controller box switched Adaptive to PID, live, in front of a class.
#pragma once

class QWidget;

namespace smarm::ui {

/// From now on, the combo boxes, spin boxes and sliders inside `root` (those there now and
/// those added later) take the wheel only while they have the keyboard focus (a click or Tab
/// gives it); otherwise the wheel scrolls the nearest scroll area around them, or does
/// nothing when there is none.
void guard_wheel(QWidget* root);

}  // namespace smarm::ui
