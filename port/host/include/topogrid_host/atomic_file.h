#ifndef TOPOGRID_HOST_ATOMIC_FILE_H
#define TOPOGRID_HOST_ATOMIC_FILE_H
// Output files that never harm what is there (the rules cp, install and rsync follow):
//   - "-" is standard output;
//   - a device, a FIFO or a socket is written straight into, never replaced by a file (the
//     root user's --json /dev/null must leave /dev/null a device);
//   - an ordinary file, existing or new, appears under its name only when it is complete: the
//     bytes go to a temporary file in the same folder (so the rename cannot cross file systems)
//     that has no name while it is written (O_TMPFILE, where the file system has it; a hidden
//     named one elsewhere), are flushed to the disk (fsync), and the file is named and renamed
//     over the target. The
//     old file's permissions (and, for root, its owner) are kept; a new file gets 0666 minus the
//     umask. A symlink is followed: its target is replaced, the link stays. A file with more
//     than one hard link is rewritten in place (as cp does), so every name sees the new bytes;
//   - a dangling symlink is refused (as cp refuses to write through one).
// prepare() does all the checking and creates the temporary file before the run, so a missing
// or read-only folder is reported before any work. An unnamed file vanishes with the process
// however it ends; a named one (and the instant between naming and renaming) is removed on
// SIGINT, SIGTERM and SIGHUP (install_output_cleanup) and by the destructor without commit().
#include <stdint.h>

#include <string>

#include "topogrid_host/map.h"

namespace topogrid_host {

class output_file {
 public:
  output_file() = default;
  ~output_file();
  output_file(const output_file&) = delete;
  output_file& operator=(const output_file&) = delete;

  // "" or the error line "PATH: problem".
  std::string prepare(const std::string& path);
  // Appends bytes (to the temporary file, or straight into the stream). "" or the error line.
  std::string write(const std::string& bytes);
  // Flushes, fsyncs and renames into place. "" or the error line; on error nothing is left.
  std::string commit();
  // Removes the temporary file (also done by the destructor).
  void discard();

  const std::string& path() const { return path_; }
  // The file this output lands in, for "same file" checks: two outputs with one identity
  // would overwrite each other, an output with an input's identity would destroy the input.
  bool same_as(const output_file& other) const;
  bool same_as(const source_file& input) const;
  const std::string& temp_path() const { return temp_; }

 private:
  enum class kind { none, standard_output, stream, replace, in_place };
  std::string fail(const std::string& problem);

  kind kind_ = kind::none;
  std::string path_;    // as given
  std::string target_;  // the file written or replaced (symlinks followed)
  std::string temp_;
  std::string identity_;  // "dev:inode" of an existing target, else "new:" + its canonical path
  int fd_ = -1;
  int slot_ = -1;  // in the signal cleanup list
  bool write_failed_ = false;
};

// Installs the SIGINT / SIGTERM / SIGHUP handler that removes every temporary file still
// registered, then lets the signal end the process as it would have.
void install_output_cleanup();

// Writes `bytes` to `path` by the rules above. Returns "" or the error line.
std::string write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace topogrid_host

#endif
