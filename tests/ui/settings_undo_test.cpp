// The workbench's undo and modified mark over every described scenario field
// (core/scenario/scenario_fields.hpp): a change of any one is an undo step named after it, and
// marks the scenario modified. Needs no display (QT_QPA_PLATFORM=offscreen).
#include "ui/session/settings_undo.hpp"

#include <gtest/gtest.h>

#include <QCoreApplication>

#include "core/scenario/presets.hpp"
#include "tests/core/scenario_field_changes.hpp"
#include "ui/session/scenario_file.hpp"

namespace smarm::ui {
namespace {

using smarm::testing::every_field_change;

TEST(SettingsUndo, EveryFieldChangeIsNamedByItsSymbol) {
  for (const Scenario& base : {Scenario{}, load_preset("paper-tracking")}) {
    for (const auto& c : every_field_change(base)) {
      const QString text = describe_change(base, c.changed);
      // The name is a file or preset opened ("open NAME"); every other field by its symbol.
      const QString expected = c.key == "name" ? "open " + QString::fromStdString(c.changed.name)
                                               : QString::fromStdString(c.symbol) + " ";
      EXPECT_TRUE(text.startsWith(expected) || text == expected.trimmed())
          << c.dotted() << ": " << text.toStdString();
    }
  }
}

TEST(SettingsUndo, ANumberChangeShowsBothValuesInTheFilesUnit) {
  Scenario a;
  Scenario b = a;
  b.plant.T_amb_C = 30.0;
  EXPECT_EQ(describe_change(a, b).toStdString(), "T_amb 25 → 30 °C");
  b = a;
  b.plant.theta_max_rad = a.plant.theta_max_rad * 80.0 / 85.0;
  EXPECT_EQ(describe_change(a, b).toStdString(), "θ_max 85 → 80°");
  b = a;
  b.actuator.v_max_V = 8.0;
  EXPECT_EQ(describe_change(a, b).toStdString(), "V_max 10 → 8");
  b = a;
  b.solver.max_steps = 5000;
  b.duration_s = 120.0;
  EXPECT_EQ(describe_change(a, b).toStdString(), "duration 60 → 120 s, max steps 100000 → 5000");
}

TEST(SettingsUndo, EveryFieldChangeIsAnUndoStepAndMarksTheFileModified) {
  const Scenario base = load_preset("step");
  for (const auto& c : every_field_change(base)) {
    std::vector<Scenario> sent;
    SettingsUndo undo([&](const Scenario& s, bool) { sent.push_back(s); });
    undo.restarted(base, c.changed);  // a file or preset opened with that field changed
    ASSERT_TRUE(undo.can_undo()) << c.dotted();
    undo.undo();
    ASSERT_EQ(sent.size(), 1u) << c.dotted();
    EXPECT_TRUE(sent.back() == base) << c.dotted();

    const ScenarioFile file(base);
    EXPECT_FALSE(file.modified(base));
    EXPECT_TRUE(file.modified(c.changed)) << c.dotted();
  }
}

}  // namespace
}  // namespace smarm::ui

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);  // QObjects, no windows
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
