#pragma once
// Test-side readers using the plain HDF5 C API, independent of the writer.

#include <hdf5.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace awj::protocol::output::testing {

struct Dataset {
  std::vector<hsize_t> dims;
  std::vector<double> doubles;
  std::vector<int> ints;
};

inline Dataset read_dataset(const std::string& file, const std::string& name, bool integer) {
  Dataset out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file);
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  if (d < 0) {
    H5Fclose(f);
    throw std::runtime_error("no dataset " + name + " in " + file);
  }
  const hid_t s = H5Dget_space(d);
  const int rank = H5Sget_simple_extent_ndims(s);
  out.dims.resize(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(s, out.dims.data(), nullptr);
  hsize_t n = 1;
  for (hsize_t v : out.dims) n *= v;
  if (n > 0) {
    if (integer) {
      out.ints.resize(n);
      H5Dread(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.ints.data());
    } else {
      out.doubles.resize(n);
      H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.doubles.data());
    }
  }
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

inline double read_double_attribute(const std::string& file, const std::string& name) {
  double value = 0.0;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file);
  const hid_t a = H5Aopen(f, name.c_str(), H5P_DEFAULT);
  if (a >= 0) {
    H5Aread(a, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(a);
  }
  H5Fclose(f);
  if (a < 0) throw std::runtime_error("no attribute " + name + " in " + file);
  return value;
}

inline std::vector<std::string> read_string_list_attribute(const std::string& file,
                                                           const std::string& name) {
  std::vector<std::string> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file);
  const hid_t a = H5Aopen(f, name.c_str(), H5P_DEFAULT);
  if (a < 0) {
    H5Fclose(f);
    throw std::runtime_error("no attribute " + name + " in " + file);
  }
  const hid_t type = H5Aget_type(a);
  const std::size_t width = H5Tget_size(type);
  const hid_t space = H5Aget_space(a);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  std::vector<char> buffer(n * width + 1, '\0');
  H5Aread(a, type, buffer.data());
  for (std::size_t i = 0; i < n; ++i) {
    const char* s = buffer.data() + i * width;
    out.emplace_back(s, strnlen(s, width));
  }
  H5Sclose(space);
  H5Tclose(type);
  H5Aclose(a);
  H5Fclose(f);
  return out;
}

}  // namespace awj::protocol::output::testing
