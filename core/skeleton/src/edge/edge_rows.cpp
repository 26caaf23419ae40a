// The out-of-line part of the fast variants' interior loops (edge_rows.h), built once for all of
// them without any variant's flags: the AVX2 loops call it too.
#include "edge/edge_rows.h"

namespace topogrid {
namespace edge {

template <typename T>
uint32_t mark_passage(const workspace<T>& ws, int32_t y, const cell<T>* row, cell<T>* c, const cell<T>* below,
                      uint32_t mp_min2) {
  const edge_vector v = vector_of(*c);
  const bool along_x = jump_along_x(jump2(v, vector_of(c[1])), jump2(v, vector_of(*below)));
  const int32_t x = ws.box().x0 + static_cast<int32_t>(c - row);
  const bool edge = passage_fits(ws, x, y, *c, along_x ? c[1] : *below, along_x, mp_min2);
  c->flags = with_edge<T>(c->flags, edge);
  return edge ? 1u : 0u;
}

template uint32_t mark_passage<int16_t>(const workspace<int16_t>&, int32_t, const cell<int16_t>*,
                                        cell<int16_t>*, const cell<int16_t>*, uint32_t);
template uint32_t mark_passage<int8_t>(const workspace<int8_t>&, int32_t, const cell<int8_t>*, cell<int8_t>*,
                                       const cell<int8_t>*, uint32_t);

}  // namespace edge
}  // namespace topogrid
