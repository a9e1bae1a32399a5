// CSV logs: every field of the sample table reaches the header, the written row and the
// reader, in the table's order, and docs/model.md §8 lists the same columns.
#include "core/io/csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace smarm {
namespace {

// A sample whose every field holds a different, awkward value.
Sample distinct_sample(double t) {
  Sample s;
  for (std::size_t i = 0; i < kNumSampleFields; ++i) {
    s.*kSampleFields[i].member = (i == 0) ? t : -1.2345678901e-3 * static_cast<double>(i + 1);
  }
  return s;
}

TEST(Csv, EveryFieldOfTheTableRoundTrips) {
  const std::vector<Sample> in = {distinct_sample(0.1 + 0.2), distinct_sample(7.0)};
  std::ostringstream out;
  write_csv(out, in);
  std::istringstream back(out.str());
  const CsvLog log = read_csv_log(back);
  ASSERT_EQ(log.columns.size(), kNumSampleFields);
  for (std::size_t i = 0; i < kNumSampleFields; ++i) {
    EXPECT_EQ(log.columns[i], kSampleFields[i].column);
  }
  ASSERT_EQ(log.samples.size(), in.size());
  for (std::size_t r = 0; r < in.size(); ++r) {
    EXPECT_EQ(log.samples[r].t_s, in[r].t_s) << "times are written exactly";
    for (const SampleField& f : kSampleFields) {
      EXPECT_NEAR(log.samples[r].*f.member, in[r].*f.member, 1e-9 * std::abs(in[r].*f.member))
          << f.column;
    }
  }
}

// A log saved by a spreadsheet as "CSV UTF-8" opens with a byte order mark; its first column
// is still t_s.
TEST(Csv, ALogWithAByteOrderMarkReadsAsWithout) {
  const std::vector<Sample> in = {distinct_sample(0.0), distinct_sample(0.5)};
  std::ostringstream out;
  write_csv(out, in);
  std::istringstream plain(out.str());
  std::istringstream marked("\xEF\xBB\xBF" + out.str());
  const CsvLog a = read_csv_log(plain);
  const CsvLog b = read_csv_log(marked);
  EXPECT_EQ(b.columns, a.columns);
  ASSERT_EQ(b.samples.size(), 2u);
  EXPECT_EQ(b.samples[1].t_s, 0.5);
  EXPECT_EQ(b.samples[1].theta_deg, a.samples[1].theta_deg);
  // Only at the very start: elsewhere the three bytes are a cell that is not a number.
  std::istringstream late(
      "t_s,theta_deg\n\xEF\xBB\xBF"
      "0,1\n");
  EXPECT_THROW(read_csv_log(late), std::runtime_error);
}

TEST(Csv, AbsentColumnsReadAsNan) {
  std::istringstream in("t_s,theta_deg,unknown\n0,1,5\n1,2,6\n");
  const CsvLog log = read_csv_log(in);
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(log.samples[1].theta_deg, 2.0);
  EXPECT_TRUE(std::isnan(log.samples[1].temperature_C));
}

TEST(Csv, TheModelDocumentListsEveryColumnInOrder) {
  std::ifstream doc(SMARM_DOCS_DIR "/model.md");
  std::stringstream ss;
  ss << doc.rdbuf();
  const std::string text = ss.str();
  const auto section = text.find("CSV columns, in order");
  ASSERT_NE(section, std::string::npos);
  std::size_t at = section;
  for (const SampleField& f : kSampleFields) {
    const std::string row = "| `" + std::string(f.column) + "` | " + std::string(f.symbol) + " | " +
                            std::string(f.unit) + " | " + std::string(f.description) + " |";
    const auto next = text.find(row, at);
    ASSERT_NE(next, std::string::npos) << "docs/model.md §8 lacks, in order: " << row;
    at = next;
  }
}

}  // namespace
}  // namespace smarm
