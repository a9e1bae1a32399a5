// The lessons the window offers are the files of resources/lessons/: each is compiled into
// the window's resources (`:/lessons/NAME`, byte for byte) and read by
// MainWindow::builtin_lessons(), and the resources hold no other. A lesson file the resources
// leave out (ui/window/CMakeLists.txt lists them) fails here, where every other test would pass
// without it. No window, no display.
#include <gtest/gtest.h>

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>
#include <QStringList>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "core/lesson/lesson.hpp"
#include "ui/window/bundled_resources.hpp"
#include "ui/window/main_window.hpp"

namespace {

const std::filesystem::path kLessons = SMARM_LESSONS_DIR;

// The lesson files in the source tree, by name: what the window reads (.json and .md).
std::set<std::string> lesson_files() {
  std::set<std::string> out;
  for (const auto& entry : std::filesystem::directory_iterator(kLessons)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".json" || ext == ".md"))
      out.insert(entry.path().filename().string());
  }
  return out;
}

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(BundledLessons, EveryLessonFileIsInTheResourcesAsItIsOnDisk) {
  smarm::ui::register_bundled_resources();
  const std::set<std::string> files = lesson_files();
  ASSERT_GE(files.size(), 4u) << kLessons;
  for (const std::string& name : files) {
    QFile bundled(":/lessons/" + QString::fromStdString(name));
    ASSERT_TRUE(bundled.open(QIODevice::ReadOnly))
        << "resources/lessons/" << name
        << " is not in the window's resources (resources/resources.qrc)";
    const QByteArray bytes = bundled.readAll();
    EXPECT_EQ(std::string(bytes.constData(), static_cast<std::size_t>(bytes.size())),
              contents(kLessons / name))
        << name;
  }
}

TEST(BundledLessons, TheResourcesHoldNoOtherLesson) {
  smarm::ui::register_bundled_resources();
  const std::set<std::string> files = lesson_files();
  const QStringList bundled = QDir(":/lessons").entryList(QDir::Files, QDir::Name);
  EXPECT_FALSE(bundled.isEmpty());
  for (const QString& name : bundled) {
    EXPECT_TRUE(files.count(name.toStdString()))
        << ":/lessons/" << name.toStdString() << " is not a file of resources/lessons/";
  }
}

TEST(BundledLessons, TheWindowOffersEveryLessonFile) {
  const std::vector<smarm::Lesson> offered = smarm::ui::MainWindow::builtin_lessons();
  std::multiset<std::string> titles;
  for (const smarm::Lesson& l : offered) titles.insert(l.title);
  const std::set<std::string> files = lesson_files();
  EXPECT_EQ(offered.size(), files.size());
  for (const std::string& name : files) {
    const smarm::Lesson l = smarm::load_lesson_file(kLessons / name);
    EXPECT_TRUE(titles.count(l.title))
        << name << ": \"" << l.title << "\" is not among MainWindow::builtin_lessons()";
  }
}
