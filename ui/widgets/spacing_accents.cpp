#include "ui/widgets/spacing_accents.hpp"

namespace smarm::ui {

QString spacing_accents(QString text) {
  text.replace(QChar(0x0302), QChar(0x02C6));
  text.replace(QChar(0x0307), QChar(0x02D9));
  return text;
}

}  // namespace smarm::ui
