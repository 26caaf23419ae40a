#include "topogrid/workspace.h"

namespace topogrid {

template <typename T>
status workspace_init(workspace<T>& ws, cell<T>* storage, size_t storage_cells, int32_t width,
                      int32_t height) {
  ws = workspace<T>();
  if (storage == nullptr) return status::bad_argument;
  if (width < 1 || height < 1 || width > max_side || height > max_side) return status::bad_size;
  // Both sides are at most 32767: the product fits in 30 bits, so in size_t on every target.
  if (storage_cells < static_cast<size_t>(width) * static_cast<size_t>(height))
    return status::buffer_too_small;
  ws.cells_ = storage;
  ws.capacity_ = storage_cells;
  ws.width_ = width;
  ws.height_ = height;
  ws.bound_width_ = width;
  ws.bound_height_ = height;
  return status::ok;
}

template status workspace_init<int16_t>(workspace<int16_t>&, cell<int16_t>*, size_t, int32_t, int32_t);
template status workspace_init<int8_t>(workspace<int8_t>&, cell<int8_t>*, size_t, int32_t, int32_t);

}  // namespace topogrid
