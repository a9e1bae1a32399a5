#include "ui/session/settings_undo.hpp"

#include <QUndoCommand>
#include <chrono>

#include "core/base/text.hpp"
#include "core/control/controller_registry.hpp"
#include "core/scenario/scenario_fields.hpp"
#include "ui/session/change_log.hpp"

namespace smarm::ui {

bool same_settings(const Scenario& a, const Scenario& b) {
  return a.controller == b.controller && a.actuator == b.actuator && a.plant == b.plant &&
         a.reference == b.reference && a.compare == b.compare &&
         a.compare_colours == b.compare_colours;
}

namespace {

QString number(double v) { return QString::fromStdString(num(v)); }

QString text(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<int>(s.size())); }

// After a value: "°" sticks to it ("30 → 45°"), and a dimensionless value has none.
QString unit_after(std::string_view unit) {
  if (unit.empty() || unit == "1") return {};
  if (unit == "deg") return "°";
  return " " + text(unit);
}

enum class Units { shown, bare };

// Every described field of the section that differs, in its order, as the Edit menu names it:
// "T_amb 25 → 30 °C", "max steps 100000 → 5000", "latent heat on", "branch rule …".
template <class Section>
QStringList field_changes(const Section& a, const Section& b, Units units = Units::shown) {
  QStringList parts;
  auto change = [&](std::string_view symbol, const QString& x, const QString& y, QString unit) {
    parts << QString("%1 %2 → %3%4").arg(text(symbol), x, y, unit);
  };
  Fields<Section>::visit(FieldVisitor{
      [&](const NumberField<Section>& f) {
        if (a.*f.member == b.*f.member) return;
        change(f.symbol, number(a.*f.member / f.to_si), number(b.*f.member / f.to_si),
               units == Units::shown ? unit_after(f.unit) : QString());
      },
      [&](const WholeField<Section>& f) {
        if (a.*f.member == b.*f.member) return;
        change(f.symbol, QString::number(a.*f.member), QString::number(b.*f.member), {});
      },
      [&](const TextField<Section>& f) {
        if (a.*f.member != b.*f.member) parts << text(f.symbol);
      },
      [&](const FlagField<Section>& f) {
        if (a.*f.member != b.*f.member) parts << text(f.symbol) + (b.*f.member ? " on" : " off");
      },
      [&]<class Enum>(const ChoiceField<Section, Enum>& f) {
        if (a.*f.member != b.*f.member) parts << text(f.symbol) + " " + text(f.name(b.*f.member));
      },
  });
  return parts;
}

// Every parameter of the kind that differs, as its table row names it: "K 10 → 5".
QStringList parameter_changes(const ControllerSettings& a, const ControllerSettings& b) {
  QStringList parts;
  for (const ControllerParam& p : find_controller_kind(b.type)->params) {
    const double x = a[p.key];
    const double y = b[p.key];
    if (x == y) continue;
    const QString symbol = QString::fromUtf8(p.symbol.data(), static_cast<int>(p.symbol.size()));
    switch (p.kind) {
      case ParamKind::number:
        parts << QString("%1 %2 → %3").arg(symbol, number(x), number(y));
        break;
      case ParamKind::flag:
        parts << symbol + (y != 0.0 ? " on" : " off");
        break;
      case ParamKind::choice: {
        const auto c = p.choices.at(static_cast<std::size_t>(y));
        parts << symbol + ": " + QString::fromUtf8(c.data(), static_cast<int>(c.size()));
        break;
      }
    }
  }
  return parts;
}

}  // namespace

QStringList changed_fields(const Scenario& a, const Scenario& b) {
  QStringList out;
  auto controller_fields = [&out](const QString& prefix, const ControllerSettings& x,
                                  const ControllerSettings& y) {
    if (x.type != y.type) {
      out << prefix + "type";
      return;
    }
    for (const ControllerParam& p : find_controller_kind(y.type)->params) {
      if (x[p.key] != y[p.key]) out << prefix + QString::fromUtf8(p.key.data(), int(p.key.size()));
    }
    if (x.voltage != y.voltage) out << prefix + "voltage";
  };
  controller_fields("controller.", a.controller, b.controller);
  if (!(a.actuator == b.actuator)) out << "actuator";
  // A change of the reference's type (ticking Manual θ_d) is not merged with moving it.
  if (a.reference != b.reference) {
    auto type = [](const std::optional<SignalSpec>& r) {
      if (!r) return QString("none");
      const std::string_view t = to_string(r->type);
      return QString::fromUtf8(t.data(), static_cast<int>(t.size()));
    };
    out << "reference " + type(a.reference) + ">" + type(b.reference);
  }
  if (!(a.plant == b.plant)) out << "plant";
  if (a.compare.size() != b.compare.size()) {
    out << "compare";
  } else {
    for (std::size_t i = 0; i < a.compare.size(); ++i) {
      controller_fields(QString("compare[%1].").arg(i), a.compare[i], b.compare[i]);
    }
  }
  return out;
}

QString describe_change(const Scenario& before, const Scenario& after) {
  if (before.name != after.name) return "open " + QString::fromStdString(after.name);
  QStringList parts;
  const ControllerSettings& a = before.controller;
  const ControllerSettings& b = after.controller;
  if (a.type != b.type) {
    parts << QString("controller %1 → %2")
                 .arg(QString::fromStdString(a.type), QString::fromStdString(b.type));
  } else {
    parts << parameter_changes(a, b);
  }
  // Compare mode: started, ended, another list, or a compared controller's gains.
  if (before.compare != after.compare) {
    if (before.compare.empty()) {
      parts << QString("compare %1 controllers").arg(after.compare.size());
    } else if (after.compare.empty()) {
      parts << "stop comparing";
    } else if (before.compare.size() != after.compare.size()) {
      parts << QString("compare %1 → %2 controllers")
                   .arg(before.compare.size())
                   .arg(after.compare.size());
    } else {
      for (std::size_t i = 1; i < after.compare.size(); ++i) {
        const ControllerSettings& x = before.compare[i];
        const ControllerSettings& y = after.compare[i];
        if (x == y) continue;
        const QString which = QString("controller %1").arg(i + 1);
        if (x.type != y.type) {
          parts << QString("%1: %2 → %3")
                       .arg(which, QString::fromStdString(x.type), QString::fromStdString(y.type));
        } else {
          for (const QString& p : parameter_changes(x, y)) parts << which + ": " + p;
        }
      }
    }
  }
  // The actuator's changes have always been named without units ("V_max 10 → 8"), and change
  // logs saved with them keep that text.
  parts << field_changes(before.actuator, after.actuator, Units::bare);
  if (before.controller.voltage != after.controller.voltage) parts << "voltage program";
  if (before.reference != after.reference) {
    const auto& x = before.reference;
    const auto& y = after.reference;
    auto type = [](const std::optional<SignalSpec>& r) {
      if (!r) return QString("none");
      const std::string_view t = to_string(r->type);
      return QString::fromUtf8(t.data(), static_cast<int>(t.size()));
    };
    if (x && y && x->type == y->type) {
      QStringList r;
      const std::pair<const char*, std::pair<double, double>> fields[] = {
          {"offset %1 → %2°", {x->offset, y->offset}},
          {"amplitude %1 → %2°", {x->amplitude, y->amplitude}},
          {"period %1 → %2 s", {x->period_s, y->period_s}},
          {"start %1 → %2 s", {x->start_s, y->start_s}}};
      for (const auto& [text, values] : fields) {
        if (values.first != values.second) {
          r << QString(text).arg(number(values.first), number(values.second));
        }
      }
      parts << "θ_d " + (r.isEmpty() ? QString("shape") : r.join(", "));
    } else {
      parts << QString("θ_d %1 → %2").arg(type(x), type(y));
    }
  }
  parts << field_changes(before.plant, after.plant);
  parts << field_changes(before, after);  // the name is "open" above
  parts << field_changes(before.solver, after.solver);
  return parts.isEmpty() ? QString("settings") : parts.join(", ");
}

class SettingsUndo::Change : public QUndoCommand {
 public:
  Change(SettingsUndo* owner, Scenario before, Scenario after, bool restart)
      : QUndoCommand(describe_change(before, after)),
        owner_(owner),
        before_(std::move(before)),
        after_(std::move(after)),
        restart_(restart) {}
  void undo() override { owner_->send(before_, restart_); }
  int id() const override { return restart_ ? -1 : 1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const Change*>(other);
    if (o->restart_ || o->at_ - at_ > kMergeWindow) return false;
    const QStringList fields = changed_fields(before_, after_);
    if (fields.isEmpty() || fields != changed_fields(o->before_, o->after_)) return false;
    after_ = o->after_;
    at_ = o->at_;
    setText(describe_change(before_, after_));
    setObsolete(same_settings(before_, after_));  // dragged back to where it started
    return true;
  }
  void redo() override {
    if (first_) {  // pushed after the simulation applied it: nothing to do yet
      first_ = false;
      return;
    }
    owner_->send(after_, restart_);
  }

 private:
  SettingsUndo* owner_;
  Scenario before_;
  Scenario after_;
  bool restart_;
  bool first_ = true;
  std::chrono::steady_clock::time_point at_ = std::chrono::steady_clock::now();
};

SettingsUndo::SettingsUndo(std::function<void(const Scenario&, bool)> send, QObject* parent)
    : QObject(parent), send_(std::move(send)) {
  stack_.setUndoLimit(100);
}

void SettingsUndo::send(const Scenario& s, bool restart) {
  expected_ = s;
  send_(s, restart);
}

bool SettingsUndo::is_echo(const Scenario& s) {
  if (!expected_ || !same_settings(*expected_, s)) return false;
  expected_.reset();
  return true;
}

void SettingsUndo::applied(const Scenario& before, const Scenario& after) {
  if (is_echo(after) || same_settings(before, after)) return;
  stack_.push(new Change(this, before, after, false));
}

void SettingsUndo::restarted(const Scenario& before, const Scenario& after) {
  if (is_echo(after) || (before == after)) return;
  stack_.push(new Change(this, before, after, true));
}

}  // namespace smarm::ui
