#ifndef TOPOGRID_HOST_FILE_BYTES_H
#define TOPOGRID_HOST_FILE_BYTES_H
// Whole-file reading shared by the readers, with the one-line error they all use.
#include <string>

#include "topogrid_host/result.h"

namespace topogrid_host {

// "PATH: no such file", "PATH: is a directory", "PATH: cannot read (...)".
result<std::string> read_file_bytes(const std::string& path);

inline std::string file_error(const std::string& path, const std::string& problem) {
  return path + ": " + problem;
}

}  // namespace topogrid_host

#endif
