#pragma once
// The one place where files reach their final name: everything is written to
// "<name>.tmp" in the same directory and renamed over "<name>" once closed.
// rename() within one directory is atomic on POSIX, so a reader (or a process
// restarted after SIGKILL) sees either the old complete file or the new one.

#include <string>
#include <string_view>

namespace awj::protocol::output {

// "<final_path>.tmp": same directory, so the rename never crosses filesystems.
std::string temporary_path(std::string_view final_path);

// Renames tmp onto final_path; on failure removes tmp and throws std::runtime_error.
void commit_temporary(const std::string& tmp, const std::string& final_path);

// Best-effort removal of a temporary that will not be committed.
void discard_temporary(const std::string& tmp) noexcept;

// Calls write_to(tmp_path), which must create and close the file, then commits
// it. If write_to throws, the temporary is removed and the final file is untouched.
template <class Writer>
void atomic_write(const std::string& final_path, Writer&& write_to) {
  const std::string tmp = temporary_path(final_path);
  try {
    write_to(tmp);
  } catch (...) {
    discard_temporary(tmp);
    throw;
  }
  commit_temporary(tmp, final_path);
}

// Writes content to path atomically (binary, no newline translation).
void atomic_write_text(const std::string& path, std::string_view content);

}  // namespace awj::protocol::output
