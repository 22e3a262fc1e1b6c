#include "protocol/output/history_table.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "protocol/output/atomic_file.hpp"
#include "protocol/output/checkpoint_archive.hpp"
#include "protocol/output/h5_file.hpp"

namespace awj::protocol::output {
namespace {

void append_csv_field(std::string& out, const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) {
    out += text;
    return;
  }
  out += '"';
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

}  // namespace

HistoryTable::HistoryTable(std::string path, std::vector<std::string> columns,
                           std::size_t expected_rows)
    : path_(std::move(path)), names_(std::move(columns)) {
  std::filesystem::path csv(path_);
  csv.replace_extension(".csv");
  csv_path_ = csv.string();
  if (csv_path_ == path_) {
    throw std::invalid_argument("history table path must not end in .csv: '" + path_ + "'");
  }
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i].empty() || names_[i].find('/') != std::string::npos || names_[i] == ".") {
      throw std::invalid_argument("history table '" + path_ + "': invalid column name '" +
                                  names_[i] + "'");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (names_[j] == names_[i]) {
        throw std::invalid_argument("history table '" + path_ + "': duplicate column '" +
                                    names_[i] + "'");
      }
    }
  }
  values_.resize(names_.size());
  for (auto& column : values_) column.reserve(expected_rows);
}

void HistoryTable::append(std::span<const double> row) {
  if (row.size() != names_.size()) {
    throw std::invalid_argument("history table '" + path_ + "': row has " +
                                std::to_string(row.size()) + " values for " +
                                std::to_string(names_.size()) + " columns");
  }
  for (std::size_t i = 0; i < row.size(); ++i) values_[i].push_back(row[i]);
  ++rows_;
}

namespace {
std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += n + '\n';
  return out;
}
}  // namespace

void HistoryTable::save(CheckpointWriter& archive, const std::string& prefix) const {
  archive.put_text(prefix + ".columns", joined(names_));
  archive.put_count(prefix + ".rows", static_cast<std::int64_t>(rows_));
  for (std::size_t i = 0; i < names_.size(); ++i) archive.put(prefix + "." + names_[i], values_[i]);
}

void HistoryTable::restore(const CheckpointReader& archive, const std::string& prefix) {
  if (archive.text(prefix + ".columns") != joined(names_)) {
    throw std::runtime_error("checkpoint '" + archive.path() + "': the history '" + prefix +
                             "' has other columns than this program's '" + path_ + "'");
  }
  const auto rows = static_cast<std::size_t>(archive.count(prefix + ".rows"));
  for (std::size_t i = 0; i < names_.size(); ++i) {
    values_[i] = archive.doubles(prefix + "." + names_[i]);
    if (values_[i].size() != rows) {
      throw std::runtime_error("checkpoint '" + archive.path() + "': column '" + names_[i] +
                               "' of '" + prefix + "' is not " + std::to_string(rows) + " rows");
    }
  }
  rows_ = rows;
}

void HistoryTable::render_csv() {
  csv_.clear();
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (i > 0) csv_ += ',';
    append_csv_field(csv_, names_[i]);
  }
  csv_ += '\n';
  char number[32];
  for (std::size_t r = 0; r < rows_; ++r) {
    for (std::size_t c = 0; c < values_.size(); ++c) {
      if (c > 0) csv_ += ',';
      // %.17g round-trips every double; non-finite values print as nan/inf.
      const int n = std::snprintf(number, sizeof number, "%.17g", values_[c][r]);
      csv_.append(number, static_cast<std::size_t>(n));
    }
    csv_ += '\n';
  }
}

void HistoryTable::flush() {
  atomic_write(path_, [&](const std::string& tmp) {
    H5File file(tmp);
    for (std::size_t c = 0; c < names_.size(); ++c) {
      file.write(names_[c], std::span<const double>(values_[c]));
    }
    file.write_attribute("columns", names_);
    file.close();
  });
  render_csv();
  atomic_write_text(csv_path_, csv_);
}

}  // namespace awj::protocol::output
