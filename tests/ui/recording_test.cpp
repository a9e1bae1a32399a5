// Recording from the window (docs/recording.md), under Xvfb: the recorder survives a stop
// that arrives while a frame is being drawn, and the window records and stops as a teacher
// does it (Record, let it run, Stop), with the video on disk and the window alive after.
#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest/QtTest>
#include <cstdint>

#include "core/scenario/presets.hpp"
#include "tests/ui/window_fixture.hpp"
#include "ui/media/recorder.hpp"
#include "ui/window/main_window.hpp"

using smarm::test::TestWindow;
using smarm::ui::LiveRecorder;
using smarm::ui::RecordingRequest;
using smarm::ui::RecordPart;

namespace {

QImage frame_of_colour(int n) {
  QImage image(64, 48, QImage::Format_RGB32);
  image.fill(QColor::fromHsv((n * 37) % 360, 200, 200));
  return image;
}

// The video's frame count as FFmpeg's own ffprobe reads it (−1 when it cannot).
int probed_frames(const QString& path) {
  QProcess probe;
  probe.start(SMARM_FFPROBE, {"-v", "error", "-count_frames", "-select_streams", "v:0",
                              "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0", path});
  if (!probe.waitForFinished(30000) || probe.exitCode() != 0) return -1;
  bool ok = false;
  const int n = QString::fromUtf8(probe.readAllStandardOutput()).trimmed().toInt(&ok);
  return ok ? n : -1;
}

}  // namespace

class RecordingTest : public QObject {
  Q_OBJECT

 private slots:
  // The window's crash: a grab that ran the event loop let the Stop click in, stop() took the
  // encoder, and the tick went on writing to it.
  void aStopReachedFromInsideAGrabEndsTheRecordingCleanly() {
    QTemporaryDir dir;
    const QString path = dir.filePath("inside.mp4");
    LiveRecorder recorder;
    int grabs = 0;
    int stopped_with = -1;
    recorder.start(path, 30, [&] {
      ++grabs;
      if (grabs == 4) stopped_with = recorder.stop();  // the user's Stop, inside the grab
      return frame_of_colour(grabs);
    });
    QTRY_VERIFY_WITH_TIMEOUT(!recorder.active(), 5000);
    QTest::qWait(200);  // ticks after the stop find nothing to do
    QCOMPARE(grabs, 4);
    QVERIFY(stopped_with >= 3);  // the frames before the interrupted grab
    QVERIFY(QFileInfo::exists(path));
    QCOMPARE(probed_frames(path), stopped_with);
  }

  void anAbandonFromInsideAGrabLeavesNoFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("abandoned.mp4");
    LiveRecorder recorder;
    int grabs = 0;
    recorder.start(path, 30, [&] {
      if (++grabs == 3) recorder.abandon();
      return frame_of_colour(grabs);
    });
    QTRY_VERIFY_WITH_TIMEOUT(!recorder.active(), 5000);
    QTest::qWait(200);
    QCOMPARE(grabs, 3);
    QVERIFY(!QFileInfo::exists(path));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 0);  // no temporary
  }

  void aRecordingCannotRestartFromInsideItsOwnGrab() {
    QTemporaryDir dir;
    LiveRecorder recorder;
    int grabs = 0;
    QString refusal;
    recorder.start(dir.filePath("first.mp4"), 30, [&] {
      if (++grabs == 2) {
        try {
          recorder.start(dir.filePath("second.mp4"), 30, [] { return frame_of_colour(0); });
        } catch (const smarm::ui::VideoError& e) {
          refusal = e.what();
        }
      }
      return frame_of_colour(grabs);
    });
    QTRY_VERIFY_WITH_TIMEOUT(grabs >= 3, 5000);
    QVERIFY2(refusal.contains("being drawn"), qPrintable(refusal));
    QVERIFY(recorder.active());
    QCOMPARE(recorder.path(), dir.filePath("first.mp4"));
    QVERIFY(recorder.stop() >= 3);
  }

  // The encoder runs on its own thread: a disk that fills up there stops the recording with
  // the reason, keeps the old file and leaves no temporary.
  void aDiskThatFillsUpStopsTheRecordingAndKeepsTheOldFile() {
    QTemporaryDir dir;
    const QString disk = dir.filePath("disk");
    QVERIFY(QDir().mkpath(disk));
    if (QProcess::execute("mount", {"-t", "tmpfs", "-o", "size=256k", "tmpfs", disk}) != 0)
      QSKIP("cannot mount a small tmpfs here (needs root): no full disk to test on");
    struct Unmount {
      QString at;
      ~Unmount() { QProcess::execute("umount", {at}); }
    } unmount{disk};
    const QString path = disk + "/talk.mp4";
    {
      QFile old(path);
      QVERIFY(old.open(QIODevice::WriteOnly));
      old.write("the old video");
    }
    LiveRecorder recorder;
    QString reason;
    connect(&recorder, &LiveRecorder::failed, [&](const QString& m) { reason = m; });
    std::uint32_t seed = 1;
    recorder.start(path, 30, [&] {  // noise: it does not compress, so the disk fills fast
      QImage noise(320, 240, QImage::Format_RGB32);
      for (int y = 0; y < noise.height(); ++y) {
        auto* line = reinterpret_cast<QRgb*>(noise.scanLine(y));
        for (int x = 0; x < noise.width(); ++x) line[x] = (seed = seed * 1664525u + 1013904223u);
      }
      return noise;
    });
    QTRY_VERIFY_WITH_TIMEOUT(!recorder.active(), 20000);
    QVERIFY2(!reason.isEmpty(), "the failure was not reported");
    QFile old(path);
    QVERIFY(old.open(QIODevice::ReadOnly));
    QCOMPARE(old.readAll(), QByteArray("the old video"));
    QCOMPARE(QDir(disk).entryList(QDir::Files | QDir::Hidden).size(), 1);  // no temporary
  }

  // As the teacher did it, four times for each part: Record, let it run, Stop from the
  // toolbar's action (delivered by the event loop, as a click is), and the window goes on.
  void recordingFromTheWindowAndStoppingItKeepsTheWindowAlive() {
    TestWindow w("paper-tracking", {.running = true, .size = QSize(1280, 720)});
    QVERIFY(w.exposed());
    QTemporaryDir dir;
    int n = 0;
    for (RecordPart part : {RecordPart::window, RecordPart::plots}) {
      for (int attempt = 0; attempt < 4; ++attempt) {
        const QString path = dir.filePath(QString("lecture-%1.mp4").arg(++n));
        RecordingRequest request;
        request.path = path;
        request.part = part;
        request.fps = 30;
        QString error;
        QVERIFY2(w.start_recording(request, &error), qPrintable(error));
        QVERIFY(w.recording());
        QVERIFY(w.record_action()->isChecked());
        // The stop comes through the event loop at a time the recorder does not choose.
        QTimer::singleShot(400 + 97 * attempt, &w, [&w] { w.record_action()->trigger(); });
        QTRY_VERIFY_WITH_TIMEOUT(!w.recording(), 10000);
        QVERIFY(!w.record_action()->isChecked());
        QVERIFY2(QFileInfo(path).size() > 0, qPrintable(path));
        QVERIFY2(probed_frames(path) >= 5, qPrintable(path));
        QVERIFY(w.running());  // the run goes on, and the window with it
      }
    }
    QTest::qWait(300);
    QVERIFY(w.isVisible());
    QVERIFY(w.history().size() > 10);
  }
};

SMARM_WINDOW_TEST_MAIN(RecordingTest)
#include "recording_test.moc"
