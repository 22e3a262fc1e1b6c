#include "protocol/output/checkpoint_archive.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "protocol/output/atomic_file.hpp"
#include "protocol/output/hdf5_quiet.hpp"

namespace awj::protocol::output {

CheckpointWriter::CheckpointWriter(std::string path)
    : path_(std::move(path)), tmp_(temporary_path(path_)), file_(tmp_) {}

CheckpointWriter::~CheckpointWriter() {
  if (!committed_) {
    try {
      file_.close();
    } catch (...) {
    }
    discard_temporary(tmp_);
  }
}

void CheckpointWriter::check_key(std::string_view key) {
  if (key.empty() || key.find('/') != std::string_view::npos) {
    throw std::invalid_argument("checkpoint '" + path_ + "': key '" + std::string(key) +
                                "' must be non-empty and hold no '/'");
  }
  if (std::find(keys_.begin(), keys_.end(), key) != keys_.end()) {
    throw std::invalid_argument("checkpoint '" + path_ + "': key '" + std::string(key) +
                                "' written twice");
  }
  keys_.emplace_back(key);
}

void CheckpointWriter::put(std::string_view key, std::span<const double> values) {
  check_key(key);
  file_.write(key, values);
}
void CheckpointWriter::put(std::string_view key, std::span<const std::int64_t> values) {
  check_key(key);
  file_.write(key, values);
}
void CheckpointWriter::put(std::string_view key, std::span<const std::int32_t> values) {
  check_key(key);
  file_.write(key, values);
}
void CheckpointWriter::put(std::string_view key, std::span<const std::uint8_t> values) {
  check_key(key);
  file_.write(key, values);
}
void CheckpointWriter::put_value(std::string_view key, double value) {
  put(key, std::span<const double>(&value, 1));
}
void CheckpointWriter::put_count(std::string_view key, std::int64_t value) {
  put(key, std::span<const std::int64_t>(&value, 1));
}
void CheckpointWriter::put_text(std::string_view key, std::string_view text) {
  put(key, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()),
                                         text.size()));
}

void CheckpointWriter::commit() {
  if (committed_) return;
  file_.close();
  commit_temporary(tmp_, path_);
  committed_ = true;
}

CheckpointReader::CheckpointReader(std::string path) : path_(std::move(path)) {
  QuietErrors quiet;
  file_ = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) {
    throw std::runtime_error("checkpoint '" + path_ + "': cannot open it (missing, or not HDF5)");
  }
}

CheckpointReader::~CheckpointReader() {
  if (file_ >= 0) {
    QuietErrors quiet;
    H5Fclose(file_);
  }
}

void CheckpointReader::fail(std::string_view key, std::string_view why) const {
  throw std::runtime_error("checkpoint '" + path_ + "', key '" + std::string(key) +
                           "': " + std::string(why));
}

bool CheckpointReader::has(std::string_view key) const {
  QuietErrors quiet;
  const std::string name(key);
  return H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0;
}

template <class T>
std::vector<T> CheckpointReader::read(std::string_view key, hid_t memory_type, int type_class,
                                      std::size_t bytes) const {
  QuietErrors quiet;
  const std::string name(key);
  if (!has(key)) fail(key, "missing (a checkpoint of another version or case?)");
  const hid_t set = H5Dopen2(file_, name.c_str(), H5P_DEFAULT);
  if (set < 0) fail(key, "not a dataset");
  const hid_t type = H5Dget_type(set);
  const bool same_type = H5Tget_class(type) == static_cast<H5T_class_t>(type_class) &&
                         H5Tget_size(type) == bytes;
  H5Tclose(type);
  const hid_t space = H5Dget_space(set);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  const int rank = H5Sget_simple_extent_ndims(space);
  H5Sclose(space);
  std::vector<T> out;
  if (!same_type || rank != 1 || n < 0) {
    H5Dclose(set);
    fail(key, "stored with another type or shape");
  }
  out.resize(static_cast<std::size_t>(n));
  const herr_t status =
      n == 0 ? 0 : H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Dclose(set);
  if (status < 0) fail(key, "cannot be read");
  return out;
}

std::vector<double> CheckpointReader::doubles(std::string_view key) const {
  return read<double>(key, H5T_NATIVE_DOUBLE, H5T_FLOAT, sizeof(double));
}
std::vector<std::int64_t> CheckpointReader::int64s(std::string_view key) const {
  return read<std::int64_t>(key, H5T_NATIVE_INT64, H5T_INTEGER, sizeof(std::int64_t));
}
std::vector<std::int32_t> CheckpointReader::int32s(std::string_view key) const {
  return read<std::int32_t>(key, H5T_NATIVE_INT32, H5T_INTEGER, sizeof(std::int32_t));
}
std::vector<std::uint8_t> CheckpointReader::bytes(std::string_view key) const {
  return read<std::uint8_t>(key, H5T_NATIVE_UINT8, H5T_INTEGER, sizeof(std::uint8_t));
}

double CheckpointReader::value(std::string_view key) const {
  const std::vector<double> v = doubles(key);
  if (v.size() != 1) fail(key, "holds " + std::to_string(v.size()) + " values, not one");
  return v[0];
}
std::int64_t CheckpointReader::count(std::string_view key) const {
  const std::vector<std::int64_t> v = int64s(key);
  if (v.size() != 1) fail(key, "holds " + std::to_string(v.size()) + " values, not one");
  return v[0];
}
std::string CheckpointReader::text(std::string_view key) const {
  const std::vector<std::uint8_t> v = bytes(key);
  return std::string(v.begin(), v.end());
}

void CheckpointReader::read_into(std::string_view key, std::span<double> out) const {
  const std::vector<double> v = doubles(key);
  if (v.size() != out.size()) {
    fail(key, "holds " + std::to_string(v.size()) + " values where the configured model has " +
                  std::to_string(out.size()) + " (a checkpoint of another case?)");
  }
  std::copy(v.begin(), v.end(), out.begin());
}

}  // namespace awj::protocol::output
