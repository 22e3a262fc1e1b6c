#pragma once
// Minimal RAII wrapper over the HDF5 C API for writing one file in one go:
// create, write whole datasets and root/dataset attributes, close. Every
// HDF5 call is checked; failures throw std::runtime_error naming the file and
// the dataset. HDF5's own error printing is silenced for the duration of
// each call, because the library must never print.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <hdf5.h>

namespace awj::protocol::output {

class H5File {
 public:
  // Creates (truncates) the file at path.
  explicit H5File(std::string path);
  ~H5File();  // closes silently if close() was not called
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  H5File(H5File&& other) noexcept;
  H5File& operator=(H5File&& other) noexcept;

  // 1-D datasets of values.size() elements.
  void write(std::string_view dataset, std::span<const double> values);
  void write(std::string_view dataset, std::span<const std::int64_t> values);
  void write(std::string_view dataset, std::span<const std::int32_t> values);
  void write(std::string_view dataset, std::span<const std::uint8_t> values);
  // 2-D row-major datasets of rows x cols; data may be null when rows*cols == 0.
  void write(std::string_view dataset, const double* data, std::size_t rows, std::size_t cols);
  void write(std::string_view dataset, const std::int64_t* data, std::size_t rows, std::size_t cols);
  void write(std::string_view dataset, const std::int32_t* data, std::size_t rows, std::size_t cols);

  // Attributes on object ("/" = the file's root group, or a dataset's path).
  void write_attribute(std::string_view name, double value, std::string_view object = "/");
  void write_attribute(std::string_view name, std::string_view value, std::string_view object = "/");
  // A 1-D array of fixed-length strings.
  void write_attribute(std::string_view name, const std::vector<std::string>& values,
                       std::string_view object = "/");

  // Closes the file, throwing if HDF5 fails to flush it. Idempotent.
  void close();

  const std::string& path() const { return path_; }

 private:
  void write_dataset(std::string_view dataset, hid_t memory_type, hid_t file_type,
                     const void* data, int rank, const hsize_t* dims);
  void write_attribute_raw(std::string_view name, std::string_view object, hid_t type,
                           hid_t space, const void* data);
  [[noreturn]] void fail(std::string_view what, std::string_view object) const;

  std::string path_;
  hid_t file_ = H5I_INVALID_HID;
};

}  // namespace awj::protocol::output
