#ifndef TOPOGRID_HOST_ATOMIC_FILE_H
#define TOPOGRID_HOST_ATOMIC_FILE_H
// A file that appears under its name only when it is complete: the bytes go to a temporary
// name in the same folder (so the rename cannot cross file systems), and commit() renames it.
// Destroying the object without commit() removes the temporary file.
#include <stdio.h>

#include <string>

namespace topogrid_host {

class atomic_file {
 public:
  atomic_file() = default;
  ~atomic_file();
  atomic_file(const atomic_file&) = delete;
  atomic_file& operator=(const atomic_file&) = delete;

  // Creates the temporary file. Returns "" or the error line ("PATH: problem").
  std::string open(const std::string& path);
  FILE* stream() const { return file_; }
  // Flushes, closes and renames. Returns "" or the error line; on error nothing is left.
  std::string commit();
  // Removes the temporary file (also done by the destructor).
  void discard();
  const std::string& temp_path() const { return temp_; }

 private:
  std::string path_;
  std::string temp_;
  FILE* file_ = nullptr;
};

// Writes `bytes` to `path` atomically. Returns "" or the error line.
std::string write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace topogrid_host

#endif
