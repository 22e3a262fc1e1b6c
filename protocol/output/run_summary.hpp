#pragma once
// A tiny ordered JSON object writer for the end-of-run summary: nested objects,
// strings, numbers, integers, booleans and arrays of numbers. Keys keep their
// insertion order; setting an existing key replaces its value in place.
// Numbers use "%.17g" (round-trip exact); NaN and infinities become null,
// since JSON has no spelling for them.

#include <concepts>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace awj::protocol::output {

class RunSummary {
 public:
  RunSummary() = default;
  RunSummary(const RunSummary& other);
  RunSummary& operator=(const RunSummary& other);
  RunSummary(RunSummary&&) noexcept = default;
  RunSummary& operator=(RunSummary&&) noexcept = default;
  ~RunSummary() = default;

  RunSummary& set(std::string_view key, std::string_view value);
  RunSummary& set(std::string_view key, const char* value) { return set(key, std::string_view(value)); }
  RunSummary& set(std::string_view key, const std::string& value) {
    return set(key, std::string_view(value));
  }
  RunSummary& set(std::string_view key, double value);
  RunSummary& set(std::string_view key, bool value);
  template <std::integral T>
    requires(!std::same_as<T, bool> && !std::same_as<T, char>)
  RunSummary& set(std::string_view key, T value) {
    if constexpr (std::signed_integral<T>) {
      return set_integer(key, static_cast<std::int64_t>(value));
    } else {
      return set_unsigned(key, static_cast<std::uint64_t>(value));
    }
  }
  RunSummary& set(std::string_view key, std::span<const double> values);
  RunSummary& set(std::string_view key, const std::vector<double>& values) {
    return set(key, std::span<const double>(values));
  }

  // The nested object under key, created empty if absent (replacing a
  // non-object value). The reference stays valid while this object lives.
  RunSummary& object(std::string_view key);

  bool empty() const { return entries_.empty(); }
  std::string to_string() const;               // pretty-printed, 2-space indent
  void write(const std::string& path) const;  // atomically, newline-terminated

 private:
  struct Entry {
    std::string key;
    std::string scalar;                  // already-serialised JSON when object is null
    std::unique_ptr<RunSummary> object;  // nested object, or null
  };
  RunSummary& set_integer(std::string_view key, std::int64_t value);
  RunSummary& set_unsigned(std::string_view key, std::uint64_t value);
  Entry& entry(std::string_view key);
  void set_scalar(std::string_view key, std::string json);
  void render(std::string& out, int depth) const;

  std::vector<Entry> entries_;
};

// key/value text escaped for a JSON string literal, quotes included.
void append_json_string(std::string& out, std::string_view text);
// "%.17g", or null when not finite.
void append_json_number(std::string& out, double value);

}  // namespace awj::protocol::output
