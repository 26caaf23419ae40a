#include "file_bytes.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

namespace topogrid_host {
namespace {

// What a file that is not an ordinary one is, for the error line.
const char* kind_problem(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISFIFO(mode)) return "is a FIFO (pipe), not an ordinary file";
  if (S_ISCHR(mode)) return "is a character device, not an ordinary file";
  if (S_ISBLK(mode)) return "is a block device, not an ordinary file";
  if (S_ISSOCK(mode)) return "is a socket, not an ordinary file";
  return "is not an ordinary file";
}

}  // namespace

input_file::~input_file() {
  if (fd_ >= 0) ::close(fd_);
}

std::string input_file::open(const std::string& path) {
  path_ = path;
  // The kind is checked before opening (opening a device can have effects of its own) and again
  // on the open descriptor (the name may have been replaced in between). O_NONBLOCK: opening a
  // FIFO with no writer returns at once instead of waiting for one.
  struct stat st;
  if (stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return file_error(path, "no such file");
    return file_error(path, strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) return file_error(path, kind_problem(st.st_mode));
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd_ < 0) return file_error(path, std::string("cannot open: ") + strerror(errno));
  if (fstat(fd_, &st) != 0) return file_error(path, strerror(errno));
  if (!S_ISREG(st.st_mode)) return file_error(path, kind_problem(st.st_mode));
  size_ = static_cast<uint64_t>(st.st_size);
  identity_.path = path;
  identity_.device = static_cast<uint64_t>(st.st_dev);
  identity_.inode = static_cast<uint64_t>(st.st_ino);
  return "";
}

bool input_file::read(void* buffer, size_t n, size_t& got) {
  got = 0;
  char* out = static_cast<char*>(buffer);
  while (got < n) {
    const ssize_t r = ::read(fd_, out + got, n - got);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return false;
    if (r == 0) break;
    got += static_cast<size_t>(r);
  }
  return true;
}

bool input_file::rewind() {
  return lseek(fd_, 0, SEEK_SET) == 0;
}

result<std::string> input_file::read_rest(size_t limit, const char* what) {
  using R = result<std::string>;
  if (size_ > limit)
    return R::failure(file_error(path_, "holds " + std::to_string(size_) + " bytes, more than " + what +
                                            " needs (" + std::to_string(limit) + ")"));
  // One byte more than the limit tells a file that grew since it was opened.
  std::string bytes(static_cast<size_t>(size_) + 1, '\0');
  size_t got = 0;
  if (!read(&bytes[0], bytes.size(), got)) return R::failure(file_error(path_, "read error"));
  if (got > size_) return R::failure(file_error(path_, "grew while being read"));
  bytes.resize(got);
  return R::success(std::move(bytes));
}

result<std::string> read_file_bytes(const std::string& path, size_t limit, const char* what) {
  input_file f;
  const std::string err = f.open(path);
  if (!err.empty()) return result<std::string>::failure(err);
  return f.read_rest(limit, what);
}

}  // namespace topogrid_host
