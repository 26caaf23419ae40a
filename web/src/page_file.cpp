// input_file (port/host/src/file_bytes.h) over the page's files (page_file.h): one file at a
// time, the one the binding is decoding. A path that is not the page's file is "no such file",
// as file_bytes.cpp says it; reading the bytes cannot fail.
#include "page_file.h"

#include <string.h>

#include "../../port/host/src/file_bytes.h"

namespace topogrid_web {
namespace {

struct page_file {
  std::string path;
  const uint8_t* bytes = nullptr;
  size_t size = 0;
  size_t position = 0;  // of the one input_file open on it
};
page_file current;

}  // namespace

page_file_scope::page_file_scope(const std::string& path, const uint8_t* bytes, size_t size) {
  current = page_file{path, bytes, size, 0};
}

page_file_scope::~page_file_scope() {
  current = page_file();
}

}  // namespace topogrid_web

namespace topogrid_host {

using topogrid_web::current;

input_file::~input_file() = default;

std::string input_file::open(const std::string& path) {
  path_ = path;
  if (!current.bytes || path != current.path) return file_error(path, "no such file");
  fd_ = 0;
  current.position = 0;
  size_ = current.size;
  identity_.path = path;
  return "";
}

bool input_file::read(void* buffer, size_t n, size_t& got) {
  got = 0;
  if (fd_ < 0 || !current.bytes) return false;
  got = current.size - current.position < n ? current.size - current.position : n;
  memcpy(buffer, current.bytes + current.position, got);
  current.position += got;
  return true;
}

bool input_file::rewind() {
  if (fd_ < 0 || !current.bytes) return false;
  current.position = 0;
  return true;
}

}  // namespace topogrid_host
