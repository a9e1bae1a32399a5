// Rig ▸ Connect… (docs/rig.md): choose the serial port of a rig (one QSerialPortInfo lists,
// or a device path typed in: a pseudo-terminal such as /dev/pts/7 is never listed), see the
// scenario whose controller and model will run against it, and connect. A device that is
// missing or not ours to open, or a rig that does not say HELLO in time, is refused with a
// line saying which.
#pragma once

#include <QDialog>
#include <QString>
#include <functional>

class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace smarm::ui {

class RigConnectDialog : public QDialog {
  Q_OBJECT
 public:
  /// Tries to connect to a device path; returns the reason it could not (empty: connected).
  /// Called on the GUI thread, and may take as long as the rig's HELLO is waited for.
  using Attempt = std::function<QString(const QString& device)>;
  /// `scenario_text` says what will run against the rig ("paper-tracking: adaptive: K 10,
  /// …"); `last_device` is filled in (empty: the first port listed).
  RigConnectDialog(const QString& scenario_text, const QString& last_device, Attempt attempt,
                   QWidget* parent = nullptr);

  /// The device path to connect to, as typed or picked.
  QString device() const;
  void set_device(const QString& path);
  /// Lists the serial ports again (the Refresh button).
  void refresh_ports();
  /// Connect: checks the path, then attempts it; accepts on success, else shows why (and
  /// returns it). Empty on success.
  QString try_connect();
  /// The reason shown for the last refused attempt (empty when none).
  QString error_text() const;

 private:
  Attempt attempt_;
  QListWidget* ports_ = nullptr;
  QLineEdit* device_ = nullptr;
  QLabel* error_ = nullptr;
  QPushButton* connect_ = nullptr;
};

/// Why `path` cannot be opened as a rig's serial port, before anything is sent to it: an
/// empty path, no such device, not a character device, or no permission to read and write it
/// (with the hint to join the dialout group). Empty when it can be tried.
QString rig_device_problem(const QString& path);

}  // namespace smarm::ui
