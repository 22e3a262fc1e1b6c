#include "protocol/output/h5_file.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "protocol/output/hdf5_quiet.hpp"

namespace awj::protocol::output {
namespace {

// Owns one HDF5 identifier of any kind and closes it with the matching call.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  Closer closer_;
};

// The innermost message of HDF5's error stack: the most specific reason.
herr_t take_message(unsigned n, const H5E_error2_t* err, void* out) {
  auto* text = static_cast<std::string*>(out);
  if (n == 0 && err->desc != nullptr) *text = err->desc;
  return 0;
}

std::string hdf5_reason() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, take_message, &text);
  H5Eclear2(H5E_DEFAULT);
  return text;
}

}  // namespace

H5File::H5File(std::string path) : path_(std::move(path)) {
  QuietErrors quiet;
  file_ = H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) fail("create file", "");
}

H5File::~H5File() {
  if (file_ >= 0) {
    QuietErrors quiet;
    H5Fclose(file_);
  }
}

H5File::H5File(H5File&& other) noexcept
    : path_(std::move(other.path_)), file_(std::exchange(other.file_, H5I_INVALID_HID)) {}

H5File& H5File::operator=(H5File&& other) noexcept {
  if (this != &other) {
    if (file_ >= 0) {
      QuietErrors quiet;
      H5Fclose(file_);
    }
    path_ = std::move(other.path_);
    file_ = std::exchange(other.file_, H5I_INVALID_HID);
  }
  return *this;
}

void H5File::close() {
  if (file_ < 0) return;
  QuietErrors quiet;
  const herr_t status = H5Fclose(file_);
  file_ = H5I_INVALID_HID;
  if (status < 0) fail("close file", "");
}

void H5File::fail(std::string_view what, std::string_view object) const {
  std::string message = "HDF5: cannot ";
  message.append(what);
  if (!object.empty()) {
    message.append(" '");
    message.append(object);
    message.append("'");
  }
  message.append(" in '");
  message.append(path_);
  message.append("'");
  const std::string reason = hdf5_reason();
  if (!reason.empty()) {
    message.append(": ");
    message.append(reason);
  }
  throw std::runtime_error(message);
}

void H5File::write_dataset(std::string_view dataset, hid_t memory_type, hid_t file_type,
                           const void* data, int rank, const hsize_t* dims) {
  if (file_ < 0) throw std::runtime_error("HDF5: file '" + path_ + "' is already closed");
  QuietErrors quiet;
  const std::string name(dataset);
  Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  if (!space.valid()) fail("create dataspace for dataset", name);
  Handle set(H5Dcreate2(file_, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                        H5P_DEFAULT),
             H5Dclose);
  if (!set.valid()) fail("create dataset", name);
  hsize_t elements = 1;
  for (int i = 0; i < rank; ++i) elements *= dims[i];
  // HDF5 rejects a null buffer even for an empty selection; nothing to write then.
  if (elements == 0) return;
  if (data == nullptr) fail("write null data to dataset", name);
  if (H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    fail("write dataset", name);
  }
}

void H5File::write(std::string_view dataset, std::span<const double> values) {
  const hsize_t dims[1] = {values.size()};
  write_dataset(dataset, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, values.data(), 1, dims);
}
void H5File::write(std::string_view dataset, std::span<const std::int64_t> values) {
  const hsize_t dims[1] = {values.size()};
  write_dataset(dataset, H5T_NATIVE_INT64, H5T_STD_I64LE, values.data(), 1, dims);
}
void H5File::write(std::string_view dataset, std::span<const std::int32_t> values) {
  const hsize_t dims[1] = {values.size()};
  write_dataset(dataset, H5T_NATIVE_INT32, H5T_STD_I32LE, values.data(), 1, dims);
}
void H5File::write(std::string_view dataset, std::span<const std::uint8_t> values) {
  const hsize_t dims[1] = {values.size()};
  write_dataset(dataset, H5T_NATIVE_UINT8, H5T_STD_U8LE, values.data(), 1, dims);
}
void H5File::write(std::string_view dataset, const double* data, std::size_t rows, std::size_t cols) {
  const hsize_t dims[2] = {rows, cols};
  write_dataset(dataset, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, data, 2, dims);
}
void H5File::write(std::string_view dataset, const std::int64_t* data, std::size_t rows,
                   std::size_t cols) {
  const hsize_t dims[2] = {rows, cols};
  write_dataset(dataset, H5T_NATIVE_INT64, H5T_STD_I64LE, data, 2, dims);
}
void H5File::write(std::string_view dataset, const std::int32_t* data, std::size_t rows,
                   std::size_t cols) {
  const hsize_t dims[2] = {rows, cols};
  write_dataset(dataset, H5T_NATIVE_INT32, H5T_STD_I32LE, data, 2, dims);
}

void H5File::write_attribute_raw(std::string_view name, std::string_view object, hid_t type,
                                 hid_t space, const void* data) {
  if (file_ < 0) throw std::runtime_error("HDF5: file '" + path_ + "' is already closed");
  const std::string attribute(name);
  const std::string target(object);
  const std::string label = target + "@" + attribute;
  Handle attr(H5Acreate_by_name(file_, target.c_str(), attribute.c_str(), type, space,
                                H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  if (!attr.valid()) fail("create attribute", label);
  if (H5Awrite(attr.get(), type, data) < 0) fail("write attribute", label);
}

void H5File::write_attribute(std::string_view name, double value, std::string_view object) {
  QuietErrors quiet;
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (!space.valid()) fail("create dataspace for attribute", name);
  write_attribute_raw(name, object, H5T_NATIVE_DOUBLE, space.get(), &value);
}

void H5File::write_attribute(std::string_view name, std::string_view value, std::string_view object) {
  QuietErrors quiet;
  // Fixed-length, null-terminated: readable by h5dump, h5py and ParaView alike.
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!type.valid() || H5Tset_size(type.get(), value.size() + 1) < 0 ||
      H5Tset_strpad(type.get(), H5T_STR_NULLTERM) < 0) {
    fail("create string type for attribute", name);
  }
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (!space.valid()) fail("create dataspace for attribute", name);
  const std::string text(value);  // provides the terminating null
  write_attribute_raw(name, object, type.get(), space.get(), text.c_str());
}

void H5File::write_attribute(std::string_view name, const std::vector<std::string>& values,
                             std::string_view object) {
  QuietErrors quiet;
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size() + 1);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!type.valid() || H5Tset_size(type.get(), width) < 0 ||
      H5Tset_strpad(type.get(), H5T_STR_NULLTERM) < 0) {
    fail("create string type for attribute", name);
  }
  const hsize_t dims[1] = {values.size()};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  if (!space.valid()) fail("create dataspace for attribute", name);
  std::vector<char> packed(std::max<std::size_t>(values.size(), 1) * width, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::memcpy(packed.data() + i * width, values[i].data(), values[i].size());
  }
  write_attribute_raw(name, object, type.get(), space.get(), packed.data());
}

}  // namespace awj::protocol::output
