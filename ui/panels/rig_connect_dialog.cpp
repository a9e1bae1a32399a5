#include "ui/panels/rig_connect_dialog.hpp"

#include <sys/stat.h>
#include <unistd.h>
#include <QApplication>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QVBoxLayout>
#include <cerrno>
#include <cstring>

namespace smarm::ui {

QString rig_device_problem(const QString& path) {
  if (path.trimmed().isEmpty()) return "no device: pick a port or type its path (/dev/ttyACM0)";
  const QByteArray native = QFile::encodeName(path);
  struct stat st {};
  if (::stat(native.constData(), &st) != 0) {
    return QString("%1: %2 (is the rig plugged in?)")
        .arg(path.left(60), QString::fromLocal8Bit(std::strerror(errno)));
  }
  if (!S_ISCHR(st.st_mode)) return QString("%1: not a serial device").arg(path.left(60));
  if (::access(native.constData(), R_OK | W_OK) != 0) {
    return QString(
               "%1: permission denied (add yourself to the dialout group: sudo adduser "
               "$USER dialout, then log in again)")
        .arg(path.left(60));
  }
  return {};
}

RigConnectDialog::RigConnectDialog(const QString& scenario_text, const QString& last_device,
                                   Attempt attempt, QWidget* parent)
    : QDialog(parent), attempt_(std::move(attempt)) {
  setObjectName("rig_connect_dialog");
  setWindowTitle("Connect to a rig");
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(
      "The rig's serial port (USB, 115200 baud). While connected, the controller runs here "
      "against the rig's measured angle, and the model runs beside it on the same voltage.");
  intro->setWordWrap(true);
  layout->addWidget(intro);

  auto* list_row = new QHBoxLayout;
  ports_ = new QListWidget;
  ports_->setObjectName("rig_ports");
  list_row->addWidget(ports_, 1);
  auto* refresh = new QPushButton("Refresh");
  connect(refresh, &QPushButton::clicked, this, &RigConnectDialog::refresh_ports);
  list_row->addWidget(refresh, 0, Qt::AlignTop);
  layout->addLayout(list_row);

  auto* device_row = new QHBoxLayout;
  device_ = new QLineEdit;
  device_->setObjectName("rig_device");
  device_->setPlaceholderText("/dev/ttyACM0, or a pseudo-terminal such as /dev/pts/7");
  device_row->addWidget(new QLabel("Device"));
  device_row->addWidget(device_, 1);
  layout->addLayout(device_row);
  connect(ports_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
    if (item) device_->setText(item->data(Qt::UserRole).toString());
  });

  auto* scenario = new QLabel("Runs: " + scenario_text);
  scenario->setObjectName("rig_scenario");
  scenario->setWordWrap(true);
  layout->addWidget(scenario);

  error_ = new QLabel;
  error_->setObjectName("rig_error");
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #b00020;");
  error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(error_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel);
  connect_ = buttons->addButton("Connect", QDialogButtonBox::AcceptRole);
  connect_->setObjectName("rig_connect");
  connect_->setDefault(true);
  connect(connect_, &QPushButton::clicked, this, [this] { try_connect(); });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);

  refresh_ports();
  if (!last_device.isEmpty()) set_device(last_device);
  resize(560, 360);
}

void RigConnectDialog::refresh_ports() {
  const QString typed = device_->text();
  ports_->clear();
  for (const QSerialPortInfo& port : QSerialPortInfo::availablePorts()) {
    QString text = port.systemLocation();
    const QString about = port.description().isEmpty() ? port.manufacturer() : port.description();
    if (!about.isEmpty()) text += "  (" + about + ")";
    auto* item = new QListWidgetItem(text, ports_);
    item->setData(Qt::UserRole, port.systemLocation());
  }
  if (ports_->count() == 0) {
    auto* none = new QListWidgetItem("No serial port found: type the device's path below");
    none->setFlags(Qt::NoItemFlags);
    ports_->addItem(none);
  } else if (typed.isEmpty()) {
    ports_->setCurrentRow(0);
  }
  if (!typed.isEmpty()) device_->setText(typed);
}

QString RigConnectDialog::device() const { return device_->text().trimmed(); }

void RigConnectDialog::set_device(const QString& path) { device_->setText(path); }

QString RigConnectDialog::error_text() const { return error_->text(); }

QString RigConnectDialog::try_connect() {
  QString why = rig_device_problem(device());
  if (why.isEmpty()) {
    error_->setText(QString("Connecting to %1…").arg(device()));
    connect_->setEnabled(false);
    QApplication::setOverrideCursor(Qt::WaitCursor);
    why = attempt_(device());
    QApplication::restoreOverrideCursor();
    connect_->setEnabled(true);
  }
  if (why.isEmpty()) {
    error_->clear();
    accept();
  } else {
    error_->setText("Not connected: " + why);
  }
  return why;
}

}  // namespace smarm::ui
