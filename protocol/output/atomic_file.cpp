#include "protocol/output/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace awj::protocol::output {

std::string temporary_path(std::string_view final_path) {
  std::string tmp;
  tmp.reserve(final_path.size() + 4);
  tmp.append(final_path);
  tmp.append(".tmp");
  return tmp;
}

void commit_temporary(const std::string& tmp, const std::string& final_path) {
  if (std::rename(tmp.c_str(), final_path.c_str()) != 0) {
    const int err = errno;
    discard_temporary(tmp);
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + final_path +
                             "': " + std::strerror(err));
  }
}

void discard_temporary(const std::string& tmp) noexcept { std::remove(tmp.c_str()); }

void atomic_write_text(const std::string& path, std::string_view content) {
  atomic_write(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (f == nullptr) {
      throw std::runtime_error("cannot create '" + tmp + "': " + std::strerror(errno));
    }
    const std::size_t written = content.empty() ? 0 : std::fwrite(content.data(), 1, content.size(), f);
    const bool write_failed = written != content.size() || std::ferror(f) != 0;
    // fclose flushes the stdio buffer, so its result matters as much as fwrite's.
    const bool close_failed = std::fclose(f) != 0;
    if (write_failed || close_failed) {
      throw std::runtime_error("cannot write '" + tmp + "' (for '" + path + "')");
    }
  });
}

}  // namespace awj::protocol::output
