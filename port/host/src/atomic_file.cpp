#include "topogrid_host/atomic_file.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <vector>

namespace topogrid_host {

atomic_file::~atomic_file() {
  discard();
}

std::string atomic_file::open(const std::string& path) {
  discard();
  path_ = path;
  // Same folder as the target, hidden, unique: mkstemp fills the X's.
  const size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string pattern = folder + "." + base + ".tmp-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) return path + ": cannot create: " + strerror(errno);
  temp_ = name.data();
  // mkstemp creates 0600; a result file should have the usual permissions (umask applies).
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, static_cast<mode_t>(0666 & ~mask));
  file_ = fdopen(fd, "wb");
  if (!file_) {
    ::close(fd);
    discard();
    return path + ": cannot open for writing";
  }
  return "";
}

std::string atomic_file::commit() {
  if (!file_) return path_ + ": not open";
  const bool write_failed = ferror(file_) != 0;
  const bool flush_failed = fflush(file_) != 0;
  const bool close_failed = fclose(file_) != 0;
  file_ = nullptr;
  if (write_failed || flush_failed || close_failed) {
    discard();
    return path_ + ": write failed";
  }
  if (rename(temp_.c_str(), path_.c_str()) != 0) {
    const std::string why = strerror(errno);
    discard();
    return path_ + ": cannot rename into place: " + why;
  }
  temp_.clear();
  return "";
}

void atomic_file::discard() {
  if (file_) {
    fclose(file_);
    file_ = nullptr;
  }
  if (!temp_.empty()) {
    unlink(temp_.c_str());
    temp_.clear();
  }
}

std::string write_file_atomically(const std::string& path, const std::string& bytes) {
  atomic_file out;
  std::string err = out.open(path);
  if (!err.empty()) return err;
  if (!bytes.empty() && fwrite(bytes.data(), 1, bytes.size(), out.stream()) != bytes.size()) {
    out.discard();
    return path + ": write failed";
  }
  return out.commit();
}

}  // namespace topogrid_host
