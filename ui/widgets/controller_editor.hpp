// Edits one controller: its kind (from the registry, core/control/controller_registry.hpp) and that
// kind's parameters, each with the widget its table row asks for (a slider with its unit
// and range for a number, a check box for a flag, a list for a choice). Switching the kind
// and back keeps the gains each kind had. Nothing here names a controller: a new registry
// row gets its controls without an edit.
#pragma once

#include <QWidget>
#include <map>
#include <string>
#include <string_view>

#include "core/control/controller_registry.hpp"

class QCheckBox;
class QComboBox;
class QVBoxLayout;

namespace smarm::ui {

class LabeledSlider;

class ControllerEditor : public QWidget {
  Q_OBJECT

 public:
  /// `with_program_kinds`: offer kinds that run a voltage program (open loop) too.
  explicit ControllerEditor(bool with_program_kinds = true, QWidget* parent = nullptr);

  /// Shows `c` without emitting anything.
  void set_settings_silently(const ControllerSettings& c);
  const ControllerSettings& settings() const { return settings_; }

  QComboBox* type_box() const { return type_; }
  /// The widgets of the shown kind's parameters (nullptr when it has no such key).
  LabeledSlider* slider(std::string_view key) const;
  QCheckBox* flag_box(std::string_view key) const;
  QComboBox* choice_box(std::string_view key) const;

 signals:
  /// A checked change of the kind or of a parameter.
  void changed(const smarm::ControllerSettings& settings);
  /// A change was refused: the message names the parameter and why.
  void refused(const QString& message);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void rebuild();
  void fit_spin_widths();
  void on_type_chosen();
  void on_param(std::string_view key, double value);

  ControllerSettings settings_;
  std::map<std::string, ControllerSettings> remembered_;  ///< by type
  QComboBox* type_;
  QWidget* params_ = nullptr;
  QVBoxLayout* layout_;
  std::map<std::string, QWidget*, std::less<>> widgets_;
};

}  // namespace smarm::ui
