#pragma once
// One process's checkpoint: named, typed arrays in one HDF5 file (one 1-D
// dataset per key at the file's root), written beside its final name and
// renamed into place on commit(), so a process killed while writing leaves
// the previous checkpoint intact. A solver saves every value its next step
// reads, bit for bit, and restores them into a freshly configured model
// (docs/architecture.md, "Checkpoint and restart").
//
// Keys are plain names without '/', e.g. "particles.x". Reading a key that
// is missing, or stored with another type, throws std::runtime_error naming
// the file and the key: a checkpoint from another version or case is refused,
// never half-read.
#include <cstddef>
#include <cstring>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/output/h5_file.hpp"

namespace awj::protocol::output {

class CheckpointWriter {
 public:
  // Creates <path>.tmp; nothing reaches path before commit().
  explicit CheckpointWriter(std::string path);
  ~CheckpointWriter();  // discards the temporary unless committed
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  void put(std::string_view key, std::span<const double> values);
  void put(std::string_view key, std::span<const std::int64_t> values);
  void put(std::string_view key, std::span<const std::int32_t> values);
  void put(std::string_view key, std::span<const std::uint8_t> values);
  // One value, stored as a dataset of one element.
  void put_value(std::string_view key, double value);
  void put_count(std::string_view key, std::int64_t value);
  void put_text(std::string_view key, std::string_view text);

  // Closes the file and renames it onto its final path.
  void commit();
  const std::string& path() const { return path_; }

 private:
  void check_key(std::string_view key);
  std::string path_, tmp_;
  H5File file_;
  std::vector<std::string> keys_;
  bool committed_ = false;
};

class CheckpointReader {
 public:
  // Opens path read-only; throws naming the path if it is missing or not HDF5.
  explicit CheckpointReader(std::string path);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  bool has(std::string_view key) const;
  std::vector<double> doubles(std::string_view key) const;
  std::vector<std::int64_t> int64s(std::string_view key) const;
  std::vector<std::int32_t> int32s(std::string_view key) const;
  std::vector<std::uint8_t> bytes(std::string_view key) const;
  double value(std::string_view key) const;        // a put_value
  std::int64_t count(std::string_view key) const;  // a put_count
  std::string text(std::string_view key) const;    // a put_text

  // Reads key into out, which must already hold exactly as many elements
  // (the freshly configured model's size); throws naming the key otherwise.
  void read_into(std::string_view key, std::span<double> out) const;

  const std::string& path() const { return path_; }

 private:
  template <class T>
  std::vector<T> read(std::string_view key, hid_t memory_type, int type_class, std::size_t bytes) const;
  [[noreturn]] void fail(std::string_view key, std::string_view why) const;
  std::string path_;
  hid_t file_ = -1;
};

// Visitors that let ONE member function list a model's state for both
// directions, so that what is saved and what is restored cannot drift apart:
//
//   template <class Visitor> void visit_state(Visitor& v) {
//     v.array("x", x_);          // std::vector of an arithmetic type
//     v.scalar("time", time_);   // an arithmetic type, bool or enum
//     auto grid = v.nested("grid"); grid_.visit_state(grid);  // keys "grid.*"
//   }
//
// Doubles are stored as they are, integers as int64 (one byte wide: uint8),
// so a restored value is the saved one bit for bit.
class CheckpointSaver {
 public:
  explicit CheckpointSaver(CheckpointWriter& archive, std::string prefix = "")
      : archive_(&archive), prefix_(std::move(prefix)) {}
  CheckpointSaver nested(std::string_view name) const {
    return CheckpointSaver(*archive_, prefix_ + std::string(name) + ".");
  }
  template <class T>
  void array(std::string_view key, const std::vector<T>& values) {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "a vector of numbers");
    const std::string k = prefix_ + std::string(key);
    if constexpr (std::is_floating_point_v<T>) {
      if constexpr (std::is_same_v<T, double>) {
        archive_->put(k, std::span<const double>(values));
      } else {
        archive_->put(k, std::vector<double>(values.begin(), values.end()));
      }
    } else if constexpr (sizeof(T) == 1) {
      archive_->put(k, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(values.data()),
                                                     values.size()));
    } else {
      archive_->put(k, std::vector<std::int64_t>(values.begin(), values.end()));
    }
  }
  template <class T>
  void scalar(std::string_view key, const T& value) {
    const std::string k = prefix_ + std::string(key);
    if constexpr (std::is_floating_point_v<T>) {
      archive_->put_value(k, static_cast<double>(value));
    } else if constexpr (std::is_enum_v<T>) {
      archive_->put_count(k, static_cast<std::int64_t>(value));
    } else {
      static_assert(std::is_integral_v<T>, "an arithmetic value, bool or enum");
      archive_->put_count(k, static_cast<std::int64_t>(value));
    }
  }
  void text(std::string_view key, const std::string& value) {
    archive_->put_text(prefix_ + std::string(key), value);
  }
  static constexpr bool saving = true;

 private:
  CheckpointWriter* archive_;
  std::string prefix_;
};

class CheckpointLoader {
 public:
  explicit CheckpointLoader(const CheckpointReader& archive, std::string prefix = "")
      : archive_(&archive), prefix_(std::move(prefix)) {}
  CheckpointLoader nested(std::string_view name) const {
    return CheckpointLoader(*archive_, prefix_ + std::string(name) + ".");
  }
  // The vector takes the saved length.
  template <class T>
  void array(std::string_view key, std::vector<T>& values) const {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "a vector of numbers");
    const std::string k = prefix_ + std::string(key);
    if constexpr (std::is_same_v<T, double>) {
      values = archive_->doubles(k);
    } else if constexpr (std::is_floating_point_v<T>) {
      const std::vector<double> v = archive_->doubles(k);
      values.assign(v.begin(), v.end());
    } else if constexpr (sizeof(T) == 1) {
      const std::vector<std::uint8_t> v = archive_->bytes(k);
      values.resize(v.size());
      std::memcpy(values.data(), v.data(), v.size());
    } else {
      const std::vector<std::int64_t> v = archive_->int64s(k);
      values.assign(v.begin(), v.end());
    }
  }
  template <class T>
  void scalar(std::string_view key, T& value) const {
    const std::string k = prefix_ + std::string(key);
    if constexpr (std::is_floating_point_v<T>) {
      value = static_cast<T>(archive_->value(k));
    } else {
      static_assert(std::is_integral_v<T> || std::is_enum_v<T>, "an arithmetic value, bool or enum");
      value = static_cast<T>(archive_->count(k));
    }
  }
  void text(std::string_view key, std::string& value) const { value = archive_->text(prefix_ + std::string(key)); }
  static constexpr bool saving = false;

 private:
  const CheckpointReader* archive_;
  std::string prefix_;
};

}  // namespace awj::protocol::output
