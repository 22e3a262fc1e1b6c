#include "protocol/output/history_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "h5_read.hpp"
#include "temp_dir.hpp"

namespace awj::protocol::output {
namespace {

using testing::read_dataset;
using testing::read_text;
using testing::TempDir;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string item;
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

TEST(HistoryTable, HistoryTableRoundTripsColumnsAndCsv) {
  TempDir dir;
  HistoryTable table(dir.file("history.h5"), {"time", "contact_force", "residual"}, 4);
  EXPECT_EQ(table.csv_path(), dir.file("history.csv"));
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 10; ++i) {  // more rows than the capacity hint
    rows.push_back({1e-7 * i, 0.1 * i + 1.0 / 3.0, std::pow(10.0, -i)});
    table.append(rows.back());
  }
  table.flush();
  EXPECT_EQ(table.rows(), 10u);

  const std::string h5 = dir.file("history.h5");
  EXPECT_EQ(testing::read_string_list_attribute(h5, "columns"),
            (std::vector<std::string>{"time", "contact_force", "residual"}));
  const char* names[3] = {"time", "contact_force", "residual"};
  for (int c = 0; c < 3; ++c) {
    const auto column = read_dataset(h5, names[c], false);
    ASSERT_EQ(column.dims, (std::vector<hsize_t>{10})) << names[c];
    for (int r = 0; r < 10; ++r) EXPECT_EQ(column.doubles[r], rows[r][c]) << names[c] << r;
  }

  std::stringstream csv(read_text(table.csv_path()));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "time,contact_force,residual");
  for (int r = 0; r < 10; ++r) {
    ASSERT_TRUE(std::getline(csv, line));
    const auto cells = split(line, ',');
    ASSERT_EQ(cells.size(), 3u);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(std::stod(cells[c]), rows[r][c]);  // exact round trip
  }
  EXPECT_FALSE(std::getline(csv, line));

  // A later flush replaces both files with the longer table.
  table.append(std::vector<double>{1.0, 2.0, 3.0});
  table.flush();
  EXPECT_EQ(read_dataset(h5, "time", false).dims, (std::vector<hsize_t>{11}));
  EXPECT_EQ(testing::count_of(read_text(table.csv_path()), "\n"), 12u);
}

TEST(HistoryTable, EmptyTableFlushesAndBadRowsAreRejected) {
  TempDir dir;
  HistoryTable table(dir.file("h.h5"), {"a", "b"});
  table.flush();
  EXPECT_EQ(read_dataset(dir.file("h.h5"), "a", false).dims, (std::vector<hsize_t>{0}));
  EXPECT_EQ(read_text(dir.file("h.csv")), "a,b\n");
  EXPECT_THROW(table.append(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(HistoryTable(dir.file("x.h5"), {"a", "a"}), std::invalid_argument);
  EXPECT_THROW(HistoryTable(dir.file("x.h5"), {"a/b"}), std::invalid_argument);
}

}  // namespace
}  // namespace awj::protocol::output
