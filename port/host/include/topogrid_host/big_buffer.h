#ifndef TOPOGRID_HOST_BIG_BUFFER_H
#define TOPOGRID_HOST_BIG_BUFFER_H
// Storage for the large work arrays of a run (the workspace): not value-initialised (the core
// writes every cell it later reads: steps 3-5 clear their zone box first), and, when it is
// large, aligned to 2 MiB and offered to the kernel for transparent huge pages (madvise), so
// that touching it costs one page fault per 2 MiB instead of one per 4 KiB. Where the OS has
// no huge pages the advice is ignored and the buffer works the same.
#include <stddef.h>
#include <stdlib.h>

#include <memory>
#include <new>

namespace topogrid_host {

void* allocate_big(size_t bytes);  // throws std::bad_alloc

// The same advice for memory allocated elsewhere and not yet touched (a vector's reserve()):
// the whole 2 MiB pages inside [p, p + bytes) are offered for huge pages.
void advise_huge_pages(void* p, size_t bytes);

template <typename T>
class big_buffer {
 public:
  big_buffer() = default;
  explicit big_buffer(size_t count) : data_(static_cast<T*>(allocate_big(count * sizeof(T)))), size_(count) {}
  T* data() const { return data_.get(); }
  size_t size() const { return size_; }

 private:
  struct release {
    void operator()(T* p) const { free(p); }
  };
  std::unique_ptr<T, release> data_;
  size_t size_ = 0;
};

}  // namespace topogrid_host

#endif
