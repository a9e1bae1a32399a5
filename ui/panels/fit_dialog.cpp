#include "ui/panels/fit_dialog.hpp"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <memory>

#include "core/fit/fit_report.hpp"
#include "core/fit/fit_solver.hpp"
#include "core/io/csv.hpp"
#include "core/sim/simulator.hpp"

namespace smarm::ui {
namespace {

// The fitted run and the log on the fit's times, from the log's first row at 0.
std::shared_ptr<FittedRun> fitted_run(const FitProblem& problem, const CsvLog& log,
                                      const FitResult& result, const std::string& path) {
  auto run = std::make_shared<FittedRun>();
  run->log_path = QString::fromStdString(path);
  const std::vector<double> values = result.values();
  run->scenario = problem.scenario_at(values);
  run->model = problem.samples(values);
  const FitData& data = problem.data();
  for (std::size_t i = 0; i < log.samples.size() && i < data.t_s.size(); ++i) {
    Sample s = log.samples[i];
    s.t_s = data.t_s[i];
    run->measured.push_back(s);
  }
  return run;
}

QString key_of(const PlantParameterInfo& info) {
  return "plant." + QString::fromUtf8(info.key.data(), static_cast<int>(info.key.size()));
}

QTableWidgetItem* text_item(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

}  // namespace

FitDialog::FitDialog(const Scenario& scenario, QWidget* parent)
    : QDialog(parent), scenario_(scenario) {
  setObjectName("fit_dialog");
  setWindowTitle("Fit to a log");
  auto* layout = new QVBoxLayout(this);

  auto* file_row = new QHBoxLayout;
  log_ = new QLineEdit;
  log_->setObjectName("fit_log");
  log_->setPlaceholderText("A CSV log: t_s, voltage_V, theta_deg and/or temperature_C");
  auto* browse = new QPushButton("Browse…");
  connect(browse, &QPushButton::clicked, this, &FitDialog::browse);
  file_row->addWidget(new QLabel("Log"));
  file_row->addWidget(log_, 1);
  file_row->addWidget(browse);
  layout->addLayout(file_row);

  // A row per plant parameter: ticked ones are fitted within their range.
  const auto table = plant_parameter_table();
  params_ = new QTableWidget(static_cast<int>(table.size()), 4);
  params_->setObjectName("fit_parameters");
  params_->setHorizontalHeaderLabels({"fit", "parameter", "from", "to"});
  params_->verticalHeader()->hide();
  for (int row = 0; row < params_->rowCount(); ++row) {
    const PlantParameterInfo& info = table[static_cast<std::size_t>(row)];
    const double value = scenario_.plant.*info.member / info.to_si;
    const auto [lo, hi] = default_fit_range(info, value);
    auto* tick = new QTableWidgetItem;
    tick->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
    tick->setCheckState(Qt::Unchecked);
    params_->setItem(row, 0, tick);
    params_->setItem(row, 1, text_item(key_of(info)));
    params_->setItem(row, 2, new QTableWidgetItem(QString::number(lo, 'g', 6)));
    params_->setItem(row, 3, new QTableWidgetItem(QString::number(hi, 'g', 6)));
  }
  params_->resizeColumnsToContents();
  layout->addWidget(params_, 2);

  auto* run_row = new QHBoxLayout;
  fit_ = new QPushButton("Fit");
  fit_->setObjectName("fit_start");
  cancel_ = new QPushButton("Cancel fit");
  cancel_->setObjectName("fit_cancel");
  cancel_->setEnabled(false);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setFormat("idle");
  connect(fit_, &QPushButton::clicked, this, &FitDialog::start);
  connect(cancel_, &QPushButton::clicked, this, &FitDialog::cancel);
  run_row->addWidget(fit_);
  run_row->addWidget(progress_, 1);
  run_row->addWidget(cancel_);
  layout->addLayout(run_row);

  results_ = new QTableWidget(0, 4);
  results_->setObjectName("fit_results");
  results_->setHorizontalHeaderLabels({"parameter", "value (95 %)", "range", "note"});
  results_->verticalHeader()->hide();
  layout->addWidget(results_, 1);
  summary_ = new QLabel;
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(summary_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  apply_ = buttons->addButton("Apply to the scenario", QDialogButtonBox::AcceptRole);
  apply_->setObjectName("fit_apply");
  apply_->setEnabled(false);
  connect(apply_, &QPushButton::clicked, this, &FitDialog::apply);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(720, 640);
}

FitDialog::~FitDialog() {
  stop_ = true;
  join();
}

void FitDialog::join() {
  if (worker_.joinable()) worker_.join();
}

void FitDialog::browse() {
  const QString path = QFileDialog::getOpenFileName(this, "Fit to a log", log_->text(),
                                                    "CSV logs (*.csv);;All files (*)");
  if (!path.isEmpty()) set_log(path);
}

void FitDialog::set_log(const QString& path) { log_->setText(path); }

void FitDialog::choose(const QString& key, double lo, double hi) {
  for (int row = 0; row < params_->rowCount(); ++row) {
    if (params_->item(row, 1)->text() != key) continue;
    params_->item(row, 0)->setCheckState(Qt::Checked);
    params_->item(row, 2)->setText(QString::number(lo, 'g', 10));
    params_->item(row, 3)->setText(QString::number(hi, 'g', 10));
  }
}

void FitDialog::start() {
  if (running()) return;
  join();
  std::vector<std::string> specs;
  for (int row = 0; row < params_->rowCount(); ++row) {
    if (params_->item(row, 0)->checkState() != Qt::Checked) continue;
    specs.push_back((params_->item(row, 1)->text() + "=" + params_->item(row, 2)->text() + ":" +
                     params_->item(row, 3)->text())
                        .toStdString());
  }
  const std::string path = log_->text().toStdString();
  result_.reset();
  apply_->setEnabled(false);
  results_->setRowCount(0);
  summary_->clear();
  fit_->setEnabled(false);
  cancel_->setEnabled(true);
  progress_->setRange(0, 0);  // busy: a fit's length is not known ahead
  progress_->setFormat("fitting…");
  stop_ = false;
  done_ = false;
  const Scenario base = scenario_;
  worker_ = std::thread([this, specs, path, base] {
    std::optional<FitResult> result;
    std::shared_ptr<FittedRun> run;
    QString error;
    try {
      if (specs.empty()) throw FitError("tick at least one parameter to fit");
      const CsvLog log = read_csv_log_file(path);
      std::vector<FitParameter> params;
      for (const auto& s : specs) params.push_back(parse_fit_parameter(s, base));
      const FitProblem problem(base, fit_data(log, {}, path), params);
      FitSettings settings;
      settings.jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
      settings.stop = &stop_;
      settings.progress = [this](const FitProgress& p) {
        const QString text =
            QString("%1: %2 runs").arg(QString::fromStdString(p.stage)).arg(p.simulations);
        QMetaObject::invokeMethod(
            this, [this, text] { progress_->setFormat(text); }, Qt::QueuedConnection);
      };
      result = fit(problem, settings);
      run = fitted_run(problem, log, *result, path);
    } catch (const Interrupted&) {
      error = "cancelled";
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    done_ = true;
    QMetaObject::invokeMethod(
        this,
        [this, result, run, error] {
          join();
          if (result) {
            show_result(*result, run);
          } else {
            show_failure(error);
          }
        },
        Qt::QueuedConnection);
  });
}

void FitDialog::cancel() { stop_ = true; }

void FitDialog::show_result(const FitResult& r, const std::shared_ptr<const FittedRun>& run) {
  result_ = r;
  fit_->setEnabled(true);
  cancel_->setEnabled(false);
  progress_->setRange(0, 1);
  progress_->setValue(1);
  progress_->setFormat(QString("done: %1 runs, %2 s").arg(r.simulations).arg(r.wall_s, 0, 'f', 1));
  results_->setRowCount(static_cast<int>(r.estimates.size()));
  for (int row = 0; row < results_->rowCount(); ++row) {
    const FitEstimate& e = r.estimates[static_cast<std::size_t>(row)];
    results_->setItem(row, 0, text_item(QString::fromStdString(e.key)));
    results_->setItem(row, 1,
                      text_item(QString::fromStdString(value_with_interval(e) + " " + e.unit)));
    results_->setItem(
        row, 2,
        text_item(QString("%1 … %2 %3").arg(e.lo).arg(e.hi).arg(QString::fromStdString(e.unit))));
    QString note = e.interval_method == "profile" ? "profile" : "";
    if (e.at_bound) note += (note.isEmpty() ? "" : ", ") + QString("at its bound");
    results_->setItem(row, 3, text_item(note));
  }
  results_->resizeColumnsToContents();
  QStringList lines;
  for (const auto& o : r.outputs) {
    lines << QString("%1: residual RMS %2 (noise %3)")
                 .arg(QString::fromStdString(o.column))
                 .arg(o.rms_residual, 0, 'g', 4)
                 .arg(o.sigma, 0, 'g', 4);
  }
  for (const auto& w : r.warnings) lines << "⚠ " + QString::fromStdString(w);
  summary_->setText(lines.join("\n"));
  apply_->setEnabled(true);
  if (run) emit fitted_run_ready(*run);
  emit finished(true);
}

void FitDialog::show_failure(const QString& why) {
  fit_->setEnabled(true);
  cancel_->setEnabled(false);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setFormat(why == "cancelled" ? "cancelled" : "failed");
  summary_->setText(why);
  emit finished(false);
}

QString FitDialog::summary_text() const { return summary_->text(); }

void FitDialog::apply() {
  if (!result_) return;
  PlantParameters p = scenario_.plant;
  for (const FitEstimate& e : result_->estimates) {
    if (!e.identified) continue;
    for (const auto& info : plant_parameter_table()) {
      if (key_of(info).toStdString() == e.key) p.*info.member = e.value * info.to_si;
    }
  }
  emit apply_requested(p);
  accept();
}

}  // namespace smarm::ui
