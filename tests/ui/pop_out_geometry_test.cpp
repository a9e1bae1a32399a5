// Where a popped-out plot's window goes (ui/plots/pop_out_window.hpp): on the screen, whatever
// its size (a 1450×420 window once opened off a 1280-wide projector's screen).
#include <gtest/gtest.h>

#include <QRect>

#include "ui/plots/pop_out_window.hpp"

using smarm::ui::pop_out_geometry;

TEST(PopOutGeometry, TwiceThePlotWhereTheScreenHasRoom) {
  const QRect screen(0, 0, 1920, 1080);
  const QRect r = pop_out_geometry(QSize(725, 210), screen);
  EXPECT_EQ(r.size(), QSize(1450, 420));
  EXPECT_TRUE(screen.contains(r));
}

TEST(PopOutGeometry, NeverLargerThanAProjectorsScreen) {
  for (const QRect screen : {QRect(0, 0, 1280, 720), QRect(0, 0, 1024, 768),
                             QRect(1920, 0, 1280, 720) /* a second screen to the right */}) {
    const QRect r = pop_out_geometry(QSize(725, 210), screen);
    EXPECT_TRUE(screen.contains(r))
        << r.x() << "," << r.y() << " " << r.width() << "x" << r.height();
    EXPECT_LE(r.width(), screen.width() * 9 / 10);
    EXPECT_GE(r.width(), 725);  // still larger than the plot was
    EXPECT_EQ(r.center().x(), screen.center().x());
  }
}

TEST(PopOutGeometry, ASmallPlotStillOpensAtAUsefulSize) {
  const QRect r = pop_out_geometry(QSize(200, 100), QRect(0, 0, 1920, 1080));
  EXPECT_EQ(r.size(), QSize(640, 420));
}
