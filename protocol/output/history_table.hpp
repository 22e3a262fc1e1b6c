#pragma once
// Per-window histories of the coupler: named double columns, appended one row
// per coupling window and written out whole on each flush(), as one HDF5 file
// (one 1-D dataset per column, names in the root attribute "columns") and a
// CSV beside it with the same stem. Both are replaced atomically, so after a
// crash the files on disk hold the table as of the last flush.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace awj::protocol::output {

class CheckpointWriter;
class CheckpointReader;

class HistoryTable {
 public:
  // columns: unique, non-empty names without '/'. expected_rows is only a
  // capacity hint; the table grows past it.
  HistoryTable(std::string path, std::vector<std::string> columns, std::size_t expected_rows = 1024);

  // row must hold one value per column, in column order.
  void append(std::span<const double> row);
  void flush();

  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& columns() const { return names_; }
  const std::vector<double>& column(std::size_t i) const { return values_.at(i); }
  const std::string& path() const { return path_; }
  const std::string& csv_path() const { return csv_path_; }

  // Checkpoint and restart: the rows so far under keys "<prefix>.*"; restore
  // refuses a checkpoint whose columns differ from this table's.
  void save(CheckpointWriter& archive, const std::string& prefix) const;
  void restore(const CheckpointReader& archive, const std::string& prefix);

 private:
  void render_csv();

  std::string path_;
  std::string csv_path_;
  std::vector<std::string> names_;
  // Column-major, so each column is written as one contiguous dataset.
  std::vector<std::vector<double>> values_;
  std::size_t rows_ = 0;
  std::string csv_;  // reused between flushes
};

}  // namespace awj::protocol::output
