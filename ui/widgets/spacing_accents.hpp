// Qt's text layout does not put a combining accent over a Greek letter in the fonts here: the
// hat of β̂ floats a line above it (and a check box, which clips its text to one line, cuts it
// off). Where the text is plain (a check box, the equations' serif), the accent follows the
// letter as a spacing mark instead: β̂ as βˆ, θ̇ as θ˙.
#pragma once

#include <QString>

namespace smarm::ui {

/// `text` with each combining circumflex (U+0302) and dot above (U+0307) as the spacing
/// modifier that follows its letter (U+02C6, U+02D9).
QString spacing_accents(QString text);

}  // namespace smarm::ui
