#include "topogrid_host/atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <vector>

namespace topogrid_host {
namespace {

// Temporary files to remove if a signal ends the run. A fixed table, written before a slot is
// marked used, so the handler reads only complete names and calls only unlink (async-signal-safe).
constexpr int cleanup_slots = 32;
char cleanup_names[cleanup_slots][PATH_MAX];
volatile sig_atomic_t cleanup_used[cleanup_slots];

int register_cleanup(const std::string& name) {
  if (name.size() >= PATH_MAX) return -1;
  for (int i = 0; i < cleanup_slots; ++i) {
    if (cleanup_used[i]) continue;
    memcpy(cleanup_names[i], name.c_str(), name.size() + 1);
    cleanup_used[i] = 1;
    return i;
  }
  return -1;
}

void unregister_cleanup(int& slot) {
  if (slot >= 0) cleanup_used[slot] = 0;
  slot = -1;
}

extern "C" void remove_temporaries_and_die(int sig) {
  for (int i = 0; i < cleanup_slots; ++i)
    if (cleanup_used[i]) unlink(cleanup_names[i]);
  signal(sig, SIG_DFL);
  raise(sig);
}

std::string errno_text() {
  return strerror(errno);
}

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool canonical(const std::string& path, std::string& out) {
  char* r = realpath(path.c_str(), nullptr);
  if (!r) return false;
  out = r;
  free(r);
  return true;
}

std::string identity_of(const struct stat& st) {
  return std::to_string(static_cast<uint64_t>(st.st_dev)) + ":" +
         std::to_string(static_cast<uint64_t>(st.st_ino));
}

bool write_all(int fd, const char* data, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    data += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

// "FOLDER/.NAME.tmp-XXXXXX", for mkstemp.
std::vector<char> temp_name_pattern(const std::string& target) {
  const std::string pattern = folder_of(target) + "/." + base_of(target) + ".tmp-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  return name;
}

// Gives the unnamed file open on fd a hidden name beside target (for the rename, which is what
// makes replacing atomic), registered for the signal cleanup. "" or the error's text.
std::string link_unnamed(int fd, const std::string& target, std::string& name_out, int& slot_out) {
  const std::string proc_path = "/proc/self/fd/" + std::to_string(fd);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::vector<char> name = temp_name_pattern(target);
    // mkstemp's six letters, without its file: linkat refuses a name that is taken.
    unsigned char noise[6];
    if (getrandom(noise, sizeof noise, 0) != static_cast<ssize_t>(sizeof noise)) return errno_text();
    static const char letters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    for (size_t i = 0; i < sizeof noise; ++i) name[name.size() - 7 + i] = letters[noise[i] % 62];
    if (linkat(AT_FDCWD, proc_path.c_str(), AT_FDCWD, name.data(), AT_SYMLINK_FOLLOW) == 0) {
      name_out = name.data();
      slot_out = register_cleanup(name_out);
      return "";
    }
    if (errno != EEXIST) return errno_text();
  }
  return "no free temporary name";
}

// Makes the rename itself durable, not only the bytes.
void sync_folder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  fsync(fd);
  ::close(fd);
}

}  // namespace

output_file::~output_file() {
  discard();
}

std::string output_file::fail(const std::string& problem) {
  discard();
  kind_ = kind::none;
  return path_ + ": " + problem;
}

std::string output_file::prepare(const std::string& path) {
  discard();
  path_ = path;
  kind_ = kind::none;
  if (path.empty()) return "'': an output file name is empty";
  if (path == "-") {
    kind_ = kind::standard_output;
    // Standard output redirected into a file ("> map.pgm" after the shell opened it) is that file.
    struct stat out_st;
    identity_ =
        fstat(STDOUT_FILENO, &out_st) == 0 && S_ISREG(out_st.st_mode) ? identity_of(out_st) : "stdout";
    return "";
  }
  struct stat link_st, st;
  mode_t new_mode = 0;
  bool existing = false;
  if (lstat(path.c_str(), &link_st) != 0) {
    if (errno != ENOENT) return fail(errno_text());
    // A new file: its folder must exist and be writable (the temporary file below proves it).
    std::string folder;
    if (!canonical(folder_of(path), folder)) return fail("no such folder (" + folder_of(path) + ")");
    target_ = (folder == "/" ? "" : folder) + "/" + base_of(path);
    identity_ = "new:" + target_;
    const mode_t mask = umask(0);
    umask(mask);
    new_mode = static_cast<mode_t>(0666 & ~mask);
  } else {
    if (stat(path.c_str(), &st) != 0) {
      if (errno == ENOENT) return fail("is a symlink to a missing file (not written through)");
      return fail(errno_text());
    }
    identity_ = identity_of(st);
    if (S_ISDIR(st.st_mode)) return fail("is a directory");
    if (!S_ISREG(st.st_mode)) {
      // A device, FIFO or socket: written into when the output is ready, never replaced.
      if (access(path.c_str(), W_OK) != 0) return fail("not writable: " + errno_text());
      target_ = path;
      kind_ = kind::stream;
      return "";
    }
    if (!canonical(path, target_)) return fail(errno_text());
    if (access(target_.c_str(), W_OK) != 0) return fail("not writable: " + errno_text());
    existing = true;
    new_mode = static_cast<mode_t>(st.st_mode & 07777);
  }
#if defined(O_TMPFILE)
  // An unnamed file (Linux): it has no name until commit() links it, so no signal, not even
  // SIGKILL, and no power cut can leave a temporary file behind. commit() names it through
  // /proc/self/fd, so it is used only where that is mounted; file systems without O_TMPFILE fall
  // back to a named file.
  if (access("/proc/self/fd", X_OK) == 0) {
    fd_ = ::open(folder_of(target_).c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, new_mode);
    if (fd_ < 0 && errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL)
      return fail("cannot create a file in " + folder_of(target_) + ": " + errno_text());
  }
#endif
  if (fd_ < 0) {
    std::vector<char> name = temp_name_pattern(target_);
    fd_ = mkostemp(name.data(), O_CLOEXEC);
    if (fd_ < 0) return fail("cannot create a file in " + folder_of(target_) + ": " + errno_text());
    temp_ = name.data();
    slot_ = register_cleanup(temp_);
  }
  // mkstemp creates 0600, O_TMPFILE applies the umask: the result gets the old file's mode, or
  // the usual one.
  fchmod(fd_, new_mode);
  if (existing && geteuid() == 0 && fchown(fd_, st.st_uid, st.st_gid) != 0) {
    // Keeping the owner is a courtesy root can offer; the bytes matter more.
  }
  kind_ = existing && st.st_nlink > 1 ? kind::in_place : kind::replace;
  return "";
}

std::string output_file::write(const std::string& bytes) {
  switch (kind_) {
    case kind::none:
      return path_ + ": not prepared";
    case kind::standard_output:
      if (!write_all(STDOUT_FILENO, bytes.data(), bytes.size()))
        return "stdout: write failed: " + errno_text();
      return "";
    case kind::stream:
      if (fd_ < 0) {
        // Opened only now: a FIFO's open waits for a reader, as cp's does.
        fd_ = ::open(target_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
        if (fd_ < 0) return fail("cannot open for writing: " + errno_text());
      }
      break;
    case kind::replace:
    case kind::in_place:
      break;
  }
  if (!write_all(fd_, bytes.data(), bytes.size())) return fail("write failed: " + errno_text());
  return "";
}

std::string output_file::commit() {
  switch (kind_) {
    case kind::none:
      return path_ + ": not prepared";
    case kind::standard_output:
      return "";
    case kind::stream: {
      const int fd = fd_;
      fd_ = -1;
      kind_ = kind::none;
      if (fd >= 0 && ::close(fd) != 0) return path_ + ": write failed: " + errno_text();
      return "";
    }
    case kind::replace:
    case kind::in_place:
      break;
  }
  if (fsync(fd_) != 0 && errno != EINVAL) return fail("cannot flush to the disk: " + errno_text());
  if (kind_ == kind::in_place) {
    // Every hard link must see the new bytes: copy the finished file into the old one.
    const int out = ::open(target_.c_str(), O_WRONLY | O_TRUNC | O_NOCTTY | O_CLOEXEC);
    if (out < 0) return fail("cannot open for writing: " + errno_text());
    bool ok = lseek(fd_, 0, SEEK_SET) == 0;
    char buffer[1 << 16];
    while (ok) {
      const ssize_t n = ::read(fd_, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ok = n == 0;
        break;
      }
      ok = write_all(out, buffer, static_cast<size_t>(n));
    }
    ok = ok && fsync(out) == 0;
    ok = ::close(out) == 0 && ok;
    if (!ok) return fail("write failed: " + errno_text());
    discard();
    kind_ = kind::none;
    return "";
  }
  if (temp_.empty()) {
    const std::string problem = link_unnamed(fd_, target_, temp_, slot_);
    if (!problem.empty()) return fail("cannot name the finished file: " + problem);
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) return fail("write failed: " + errno_text());
  if (rename(temp_.c_str(), target_.c_str()) != 0) return fail("cannot rename into place: " + errno_text());
  unregister_cleanup(slot_);
  temp_.clear();
  kind_ = kind::none;
  sync_folder(folder_of(target_));
  return "";
}

void output_file::discard() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (!temp_.empty()) {
    unlink(temp_.c_str());
    temp_.clear();
  }
  unregister_cleanup(slot_);
}

bool output_file::same_as(const output_file& other) const {
  return !identity_.empty() && identity_ == other.identity_;
}

bool output_file::same_as(const source_file& input) const {
  return identity_ == std::to_string(input.device) + ":" + std::to_string(input.inode);
}

void install_output_cleanup() {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = remove_temporaries_and_die;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    // A signal the parent told us to ignore (nohup, a background job) stays ignored.
    struct sigaction old;
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(sig, &sa, nullptr);
  }
}

std::string write_file_atomically(const std::string& path, const std::string& bytes) {
  output_file out;
  std::string err = out.prepare(path);
  if (err.empty()) err = out.write(bytes);
  if (err.empty()) err = out.commit();
  return err;
}

}  // namespace topogrid_host
