#include "ui/session/change_log.hpp"

#include "ui/session/settings_undo.hpp"

namespace smarm::ui {

bool ChangeLog::record(const Scenario& before, const Scenario& after, double t_s,
                       Clock::time_point now) {
  const QStringList fields = changed_fields(before, after);
  if (fields.isEmpty()) return false;
  if (fields == fields_ && last_ && now - *last_ < kMergeWindow) {
    // The same fields again (a drag): one marker, from where it started to where it is.
    if (same_settings(before_, after)) {
      markers_.pop_back();
      fields_.clear();  // back where it started: the next change is a marker of its own
    } else {
      markers_.back().label = describe_change(before_, after).toStdString();
    }
  } else {
    markers_.push_back({t_s, describe_change(before, after).toStdString()});
    before_ = before;
    fields_ = fields;
  }
  last_ = now;
  return true;
}

void ChangeLog::restore(std::vector<ChangeMarker> markers) {
  clear();
  markers_ = std::move(markers);
}

void ChangeLog::clear() {
  markers_.clear();
  fields_.clear();
  last_.reset();
}

}  // namespace smarm::ui
