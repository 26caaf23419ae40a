#ifndef TOPOGRID_WEB_PAGE_FILE_H
#define TOPOGRID_WEB_PAGE_FILE_H
// The page's files for the host's readers (port/host/src/file_bytes.h's input_file): bytes the
// worker copied into the module's memory, named by the path the command line would be given.
// page_file.cpp defines input_file over them, in place of file_bytes.cpp, so the module makes
// no file system calls and its loader carries no file system (docs/web.md).
#include <stddef.h>
#include <stdint.h>

#include <string>

namespace topogrid_web {

// `bytes` (the caller's, kept until the scope ends) is the file `path` while the scope lasts.
class page_file_scope {
 public:
  page_file_scope(const std::string& path, const uint8_t* bytes, size_t size);
  ~page_file_scope();
  page_file_scope(const page_file_scope&) = delete;
  page_file_scope& operator=(const page_file_scope&) = delete;
};

}  // namespace topogrid_web

#endif
