#ifndef TOPOGRID_HOST_FILE_BYTES_H
#define TOPOGRID_HOST_FILE_BYTES_H
// Reading input files, shared by the readers: each input is opened once, must be an ordinary
// file (a device such as /dev/zero, a FIFO or a folder is refused before a byte is read, so
// nothing can be read without end or wait for a writer), and is read only as far as its
// reader needs, with the one-line error they all use.
#include <stddef.h>
#include <stdint.h>

#include <string>

#include "topogrid_host/map.h"
#include "topogrid_host/result.h"

namespace topogrid_host {

inline std::string file_error(const std::string& path, const std::string& problem) {
  return path + ": " + problem;
}

// An open input file. Closed by the destructor.
class input_file {
 public:
  input_file() = default;
  ~input_file();
  input_file(const input_file&) = delete;
  input_file& operator=(const input_file&) = delete;

  // "" or "PATH: no such file", "PATH: is a directory", "PATH: is a FIFO, not an ordinary file"...
  std::string open(const std::string& path);
  const std::string& path() const { return path_; }
  uint64_t size() const { return size_; }  // bytes in the file when it was opened
  source_file identity() const { return identity_; }
  // Reads up to `n` bytes, fewer only at the end of the file. False on a read error.
  bool read(void* buffer, size_t n, size_t& got);
  // Back to the first byte (a reader that looked at the magic bytes). False on failure.
  bool rewind();
  // Everything from the current position to the end of the file, refused ("PATH: N bytes, more
  // than WHAT needs") when the file holds more than `limit` bytes.
  result<std::string> read_rest(size_t limit, const char* what);

 private:
  int fd_ = -1;
  uint64_t size_ = 0;
  std::string path_;
  source_file identity_;
};

// The whole of a small file (a YAML): open, kind check and size cap in one call.
result<std::string> read_file_bytes(const std::string& path, size_t limit, const char* what);

}  // namespace topogrid_host

#endif
