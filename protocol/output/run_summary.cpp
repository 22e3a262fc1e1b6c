#include "protocol/output/run_summary.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "protocol/output/atomic_file.hpp"

namespace awj::protocol::output {

void append_json_string(std::string& out, std::string_view text) {
  static constexpr char hex[] = "0123456789abcdef";
  out += '"';
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          out += "\\u00";
          out += hex[c >> 4];
          out += hex[c & 0xF];
        } else {
          out += ch;  // UTF-8 passes through unchanged
        }
    }
  }
  out += '"';
}

void append_json_number(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buffer[32];
  const int n = std::snprintf(buffer, sizeof buffer, "%.17g", value);
  out.append(buffer, static_cast<std::size_t>(n));
}

RunSummary::RunSummary(const RunSummary& other) { *this = other; }

RunSummary& RunSummary::operator=(const RunSummary& other) {
  if (this == &other) return *this;
  std::vector<Entry> copy;
  copy.reserve(other.entries_.size());
  for (const Entry& e : other.entries_) {
    copy.push_back({e.key, e.scalar, e.object ? std::make_unique<RunSummary>(*e.object) : nullptr});
  }
  entries_ = std::move(copy);
  return *this;
}

RunSummary::Entry& RunSummary::entry(std::string_view key) {
  for (Entry& e : entries_) {
    if (e.key == key) return e;
  }
  entries_.push_back({std::string(key), {}, nullptr});
  return entries_.back();
}

void RunSummary::set_scalar(std::string_view key, std::string json) {
  Entry& e = entry(key);
  e.object.reset();
  e.scalar = std::move(json);
}

RunSummary& RunSummary::set(std::string_view key, std::string_view value) {
  std::string json;
  json.reserve(value.size() + 2);
  append_json_string(json, value);
  set_scalar(key, std::move(json));
  return *this;
}

RunSummary& RunSummary::set(std::string_view key, double value) {
  std::string json;
  append_json_number(json, value);
  set_scalar(key, std::move(json));
  return *this;
}

RunSummary& RunSummary::set(std::string_view key, bool value) {
  set_scalar(key, value ? "true" : "false");
  return *this;
}

RunSummary& RunSummary::set_integer(std::string_view key, std::int64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  set_scalar(key, std::string(buffer, result.ptr));
  return *this;
}

RunSummary& RunSummary::set_unsigned(std::string_view key, std::uint64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  set_scalar(key, std::string(buffer, result.ptr));
  return *this;
}

RunSummary& RunSummary::set(std::string_view key, std::span<const double> values) {
  std::string json = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) json += ", ";
    append_json_number(json, values[i]);
  }
  json += ']';
  set_scalar(key, std::move(json));
  return *this;
}

RunSummary& RunSummary::object(std::string_view key) {
  Entry& e = entry(key);
  if (!e.object) {
    e.scalar.clear();
    e.object = std::make_unique<RunSummary>();
  }
  return *e.object;
}

void RunSummary::render(std::string& out, int depth) const {
  if (entries_.empty()) {
    out += "{}";
    return;
  }
  const std::string indent(static_cast<std::size_t>(2 * (depth + 1)), ' ');
  out += "{\n";
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    out += indent;
    append_json_string(out, e.key);
    out += ": ";
    if (e.object) {
      e.object->render(out, depth + 1);
    } else {
      out += e.scalar;
    }
    if (i + 1 < entries_.size()) out += ',';
    out += '\n';
  }
  out.append(static_cast<std::size_t>(2 * depth), ' ');
  out += '}';
}

std::string RunSummary::to_string() const {
  std::string out;
  render(out, 0);
  return out;
}

void RunSummary::write(const std::string& path) const {
  std::string text = to_string();
  text += '\n';
  atomic_write_text(path, text);
}

}  // namespace awj::protocol::output
