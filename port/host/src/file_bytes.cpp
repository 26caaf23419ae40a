#include "file_bytes.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

namespace topogrid_host {

result<std::string> read_file_bytes(const std::string& path) {
  struct stat st;
  if (stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return result<std::string>::failure(file_error(path, "no such file"));
    return result<std::string>::failure(file_error(path, strerror(errno)));
  }
  if (S_ISDIR(st.st_mode)) return result<std::string>::failure(file_error(path, "is a directory"));
  FILE* f = fopen(path.c_str(), "rb");
  if (!f)
    return result<std::string>::failure(file_error(path, std::string("cannot open: ") + strerror(errno)));
  std::string bytes;
  char buffer[1 << 16];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, f)) > 0) bytes.append(buffer, n);
  const bool failed = ferror(f) != 0;
  fclose(f);
  if (failed) return result<std::string>::failure(file_error(path, "read error"));
  return result<std::string>::success(std::move(bytes));
}

}  // namespace topogrid_host
