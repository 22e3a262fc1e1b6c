#pragma once
// Turns HDF5's automatic error printing off for one scope and restores
// whatever the application had set: the library must never print, and our
// own messages name the file and the dataset instead.
#include <hdf5.h>

namespace awj::protocol::output {

class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

}  // namespace awj::protocol::output
