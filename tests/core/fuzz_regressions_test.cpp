// Every fuzz seed and every input a fuzzer ever crashed on (tests/fuzz/regressions/TARGET/)
// goes through the fuzz targets' code in the normal test suite, so a finding stays fixed
// without a fuzzing build.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/fuzz/fuzz_entries.hpp"

namespace smarm {
namespace {

namespace fs = std::filesystem;

int replay_folder(const fs::path& dir, void (*entry)(const std::uint8_t*, std::size_t)) {
  int count = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const auto& f : fs::directory_iterator(dir)) {
    if (!f.is_regular_file() || f.path().filename() == ".gitkeep") continue;
    std::ifstream in(f.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    SCOPED_TRACE(f.path().string());
    entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++count;
  }
  return count;
}

const fs::path kFuzz = SMARM_FUZZ_DIR;

TEST(FuzzRegressions, ScenarioParser) {
  const int n = replay_folder(kFuzz / "seeds/scenario", fuzz::scenario_text) +
                replay_folder(kFuzz / "regressions/scenario", fuzz::scenario_text) +
                replay_folder(SMARM_PRESETS_DIR, fuzz::scenario_text);
  EXPECT_GE(n, 5);
}

TEST(FuzzRegressions, OverrideParser) {
  EXPECT_GE(replay_folder(kFuzz / "seeds/override", fuzz::overrides) +
                replay_folder(kFuzz / "regressions/override", fuzz::overrides),
            4);
}

TEST(FuzzRegressions, CsvLogReader) {
  EXPECT_GE(replay_folder(kFuzz / "seeds/csv_log", fuzz::csv_log) +
                replay_folder(kFuzz / "regressions/csv_log", fuzz::csv_log),
            3);
}

TEST(FuzzRegressions, ShardReader) {
  EXPECT_GE(replay_folder(kFuzz / "seeds/shard", fuzz::shard) +
                replay_folder(kFuzz / "regressions/shard", fuzz::shard),
            4);
}

// The built-in lessons are seeds too.
TEST(FuzzRegressions, LessonReaders) {
  EXPECT_GE(replay_folder(kFuzz / "seeds/lesson_json", fuzz::lesson_json) +
                replay_folder(kFuzz / "regressions/lesson_json", fuzz::lesson_json) +
                replay_folder(kFuzz / "seeds/lesson_markdown", fuzz::lesson_markdown) +
                replay_folder(kFuzz / "regressions/lesson_markdown", fuzz::lesson_markdown),
            2);
  int builtin = 0;
  for (const auto& f : fs::directory_iterator(SMARM_LESSONS_DIR)) {
    std::ifstream in(f.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    SCOPED_TRACE(f.path().string());
    (f.path().extension() == ".md" ? fuzz::lesson_markdown : fuzz::lesson_json)(
        reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++builtin;
  }
  EXPECT_EQ(builtin, 4);
}

}  // namespace
}  // namespace smarm
