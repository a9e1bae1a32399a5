// Files in and out (core/file_io): what is read is bounded and regular; what is written is
// whole or not at all, keeps the replaced file's mode, and leaves no temporary.
#include "core/base/file_io.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace smarm {
namespace {

namespace fs = std::filesystem;

class FileIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("smarm_file_io_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path path(const std::string& name) const { return dir_ / name; }
  std::string slurp(const fs::path& p) const {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  fs::path dir_;
};

TEST_F(FileIoTest, ReadsRegularFilesUpToTheirBound) {
  std::ofstream(path("a.txt")) << "hello";
  EXPECT_EQ(read_file(path("a.txt"), 5), "hello");
  EXPECT_THROW(read_file(path("a.txt"), 4), FileError);
  EXPECT_THROW(read_file("/dev/zero", 1 << 20), FileError);
  EXPECT_THROW(read_file(dir_, 1 << 20), FileError);
  try {
    read_file(path("absent"), 10);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("absent"), std::string::npos);
  }
}

TEST_F(FileIoTest, ACommittedFileReplacesTheOldOneAndKeepsItsMode) {
  std::ofstream(path("out.csv")) << "old";
  ASSERT_EQ(chmod(path("out.csv").c_str(), 0640), 0);
  {
    AtomicFile f(path("out.csv"));
    f.stream() << "new contents";
    EXPECT_EQ(slurp(path("out.csv")), "old") << "not replaced before commit";
    f.commit();
  }
  EXPECT_EQ(slurp(path("out.csv")), "new contents");
  struct stat st {};
  ASSERT_EQ(stat(path("out.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(entries(), 1u);
}

TEST_F(FileIoTest, AnUncommittedFileLeavesTheOldOneAndNoTemporary) {
  std::ofstream(path("out.csv")) << "old";
  {
    AtomicFile f(path("out.csv"));
    f.stream() << "half";
  }  // e.g. an exception on the way out
  EXPECT_EQ(slurp(path("out.csv")), "old");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(FileIoTest, WriteErrorsAreReportedAtCommit) {
  AtomicFile f("/dev/full");
  f.write(std::string(1 << 20, 'x'));
  try {
    f.commit();
    FAIL() << "a write to a full device succeeded";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
}

TEST_F(FileIoTest, BadTargetsAreRefusedWhenOpened) {
  for (const fs::path& bad : {fs::path(""), dir_, path("no/such/folder/x.csv")}) {
    EXPECT_THROW(AtomicFile{bad}, FileError) << bad;
  }
}

TEST_F(FileIoTest, TheSidecarSitsBesideTheLog) {
  EXPECT_EQ(scenario_sidecar_path("runs/a.csv"), fs::path("runs/a.scenario.json"));
}

}  // namespace
}  // namespace smarm
