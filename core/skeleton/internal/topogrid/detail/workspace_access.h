#ifndef TOPOGRID_DETAIL_WORKSPACE_ACCESS_H
#define TOPOGRID_DETAIL_WORKSPACE_ACCESS_H
// Write access to a workspace's state and size, for the stages of core/ and for code that
// restores a workspace from outside (the C API, test fixtures that draw a vector field by
// hand). Not installed: a firmware caller reads the workspace through its accessors, and
// every stage's check() refuses a state that does not fit the storage.
#include "topogrid/workspace.h"

namespace topogrid {
namespace detail {

template <typename T>
struct workspace_access {
  static workspace_state& state(workspace<T>& ws) { return ws.state_; }
  // The size the next stage's check() compares with the bound one (the C API's struct may
  // carry a size its caller changed).
  static void set_size(workspace<T>& ws, int32_t width, int32_t height) {
    ws.width_ = width;
    ws.height_ = height;
  }
};

template <typename T>
workspace_state& state_of(workspace<T>& ws) {
  return workspace_access<T>::state(ws);
}

}  // namespace detail
}  // namespace topogrid

#endif
