#ifndef TOPOGRID_VEDM_ROWS_H
#define TOPOGRID_VEDM_ROWS_H
// The row sweeps of step 4 arranged for speed in plain C++ (the portable and Cortex-M DSP
// variants): the same candidates in the same order as the specification (vedm_plain.cpp), so
// the same vectors.
//
// The neighbour along the sweep is the pixel just finished, so its vector and squared norm stay
// in registers and the candidate's norm is updated, not recomputed: this serial chain is what
// bounds the speed of the pass. What does not depend on it (the pixel's own vector and the
// other row's three candidates) is prepared ahead, run_length pixels at a time, in a loop the
// compiler can unroll and schedule.
#include "topogrid/vedm_kernel.h"
#include "vedm/vedm_passes.h"

namespace topogrid {
namespace detail {
namespace vedm_rows {

// Pixels prepared ahead of the chain at a time: enough for the loop to pipeline, small enough
// for the stack of the smallest targets (16 bytes each).
constexpr int32_t run_length = 16;

// A pixel's value before the serial chain of its sweep: its vector (the first minimum of the
// pixel's own vector and, in sweeps with another row, that row's three candidates) and the key
// the chain's candidate must beat. The chain comes between the pixel's own vector and the
// other row's candidates in the candidate order, so with strict-less replacement it wins
// against the own vector only when shorter and against the other row's best also when equal:
// key = 2 n2, plus 1 when the other row's candidate won. n2 <= 2 * 32766^2 < 2^31, so the key
// fits in uint32. Fixed pixels (seeds and pixels not reached) have key 0, which nothing beats.
struct pending {
  int32_t x, y;  // the vector, or (none, none)
  uint32_t n2;   // UINT32_MAX without a vector
  uint32_t key;  // UINT32_MAX for a reached pixel without a vector
};

template <typename T>
TOPOGRID_ALWAYS_INLINE best_vector load(const cell<T>& c) {
  best_vector b;
  const bool has = c.dx != coord_traits<T>::none;
  b.x = c.dx;
  b.y = c.dy;
  b.n2 = has ? norm2(c.dx, c.dy) : UINT32_MAX;
  return b;
}

template <typename T>
TOPOGRID_ALWAYS_INLINE void take(best_vector& b, const cell<T>& n, int32_t ox, int32_t oy) {
  if (n.dx != coord_traits<T>::none) relax(b, n.dx, n.dy, ox, oy);
}

// The other row's candidates one at a time, as the specification takes them (prepare() writes
// them out inline: a policy function returning the best one measured about 10 % slower on the
// Cortex-M0+). A variant with its own way of taking them says `packed` and provides
// best<oy>(o, left, right), the first minimum of the three candidates at o[-1], o[0], o[1].
struct plain_other_row {
  static constexpr bool packed = false;
};

// The row-parallel part of a sweep for n pixels from c in direction dir: nothing here depends
// on the serial chain. `other` points at the cell of the other row in c's column (unused
// without has_other); i is c's column, for the row's two ends. `edges`: the run holds the row's
// first or last pixel, whose other-row neighbour at -1 or +1 does not exist; the other runs
// skip those tests.
template <typename Other, bool fresh, bool has_other, bool edges, int32_t dir, int32_t oy, typename T>
TOPOGRID_ALWAYS_INLINE void prepare(const cell<T>* c, const cell<T>* other, int32_t i, int32_t last,
                                    int32_t n, pending* out) {
  const T none = coord_traits<T>::none;
  for (int32_t k = 0; k < n; ++k, i += dir) {
    const cell<T>& cur = c[static_cast<ptrdiff_t>(k) * dir];
    const cell<T>* o = other + static_cast<ptrdiff_t>(k) * dir;
    const bool reached = (cur.flags & flag::reached) != 0;
    best_vector own;
    if (fresh && reached) {
      own.x = own.y = none;
      own.n2 = UINT32_MAX;
    } else {
      own = load(cur);
    }
    bool from_other = false;
    if (has_other && reached) {
      best_vector u;
      if constexpr (Other::packed) {
        u = Other::template best<oy>(o, !edges || i > 0, !edges || i < last);
      } else {
        u.x = u.y = none;
        u.n2 = UINT32_MAX;
        if (!edges || i > 0) take(u, o[-1], -1, oy);
        take(u, o[0], 0, oy);
        if (!edges || i < last) take(u, o[1], 1, oy);
      }
      from_other = u.n2 < own.n2;
      if (from_other) own = u;
    }
    pending& p = out[k];
    p.x = own.x;
    p.y = own.y;
    p.n2 = own.n2;
    const uint32_t key = own.n2 == UINT32_MAX ? UINT32_MAX : 2u * own.n2 + (from_other ? 1u : 0u);
    p.key = reached ? key : 0u;
  }
}

// The serial chain over n prepared pixels from c: the previous pixel's final vector, moved by
// one pixel along the row, against each prepared value. Writes the results.
template <int32_t dir, typename T>
TOPOGRID_ALWAYS_INLINE void chain_run(cell<T>* c, int32_t n, const pending* in, best_vector& chain) {
  constexpr int32_t ox = -dir;
  int32_t x = chain.x, y = chain.y;
  uint32_t n2 = chain.n2;
  for (int32_t k = 0; k < n; ++k) {
    const pending& p = in[k];
    // |(x + ox, y)|^2 = |(x, y)|^2 + 2 ox x + 1, exact modulo 2^32; meaningless without a vector.
    const uint32_t cn = n2 + 1u + static_cast<uint32_t>(2 * ox * x);
    const uint32_t ck = n2 == UINT32_MAX ? UINT32_MAX : 2u * cn;
    const bool wins = ck < p.key;
    x = wins ? x + ox : p.x;
    y = wins ? y : p.y;
    n2 = wins ? cn : p.n2;
    c[static_cast<ptrdiff_t>(k) * dir].dx =
        static_cast<T>(x);  // |x| < box width <= coord_traits<T>::max_box, or none
    c[static_cast<ptrdiff_t>(k) * dir].dy = static_cast<T>(y);
  }
  chain.x = x;
  chain.y = y;
  chain.n2 = n2;
}

// The sweeps of vedm_passes.h, with the other row's candidates taken by Other. Inlined into the
// passes, as they were before the variants had files of their own: one frame on the stack,
// whose arrays the sweeps share, and the same code on the targets.
template <typename T, typename Other>
struct rows {
  // The chain is the only candidate besides the pixel's own vector, which is at hand: nothing
  // to prepare ahead, the chain runs straight through.
  template <bool count, int32_t dir>
  static TOPOGRID_ALWAYS_INLINE uint32_t chain_sweep(cell<T>* row, int32_t last) {
    constexpr int32_t ox = -dir;
    const T none = coord_traits<T>::none;
    int32_t x = none, y = none;
    uint32_t n2 = UINT32_MAX, missing = 0;
    for (int32_t i = dir > 0 ? 0 : last, k = 0; k <= last; ++k, i += dir) {
      cell<T>* const c = row + i;
      const int32_t own_x = c->dx, own_y = c->dy;
      const bool reached = (c->flags & flag::reached) != 0, has = own_x != none;
      const uint32_t own_n2 = has ? norm2(own_x, own_y) : UINT32_MAX;
      const uint32_t key = reached ? (has ? 2u * own_n2 : UINT32_MAX) : 0u;
      const uint32_t cn = n2 + 1u + static_cast<uint32_t>(2 * ox * x);
      const uint32_t ck = n2 == UINT32_MAX ? UINT32_MAX : 2u * cn;
      const bool wins = ck < key;
      x = wins ? x + ox : own_x;
      y = wins ? y : own_y;
      n2 = wins ? cn : own_n2;
      c->dx = static_cast<T>(x);
      c->dy = static_cast<T>(y);
      if (count) missing += key == UINT32_MAX && n2 == UINT32_MAX;
    }
    return missing;
  }

  template <bool fresh, bool has_other, int32_t dir, int32_t oy>
  static TOPOGRID_ALWAYS_INLINE void sweep(cell<T>* row, int32_t last, const cell<T>* other) {
    pending run[run_length];
    best_vector chain;  // the previous pixel's final vector
    chain.x = chain.y = coord_traits<T>::none;
    chain.n2 = UINT32_MAX;
    for (int32_t done = 0; done <= last;) {
      const int32_t n = last + 1 - done < run_length ? last + 1 - done : run_length;
      const int32_t i0 = dir > 0 ? done : last - done;
      if (done == 0 || done + n > last) {
        prepare<Other, fresh, has_other, true, dir, oy>(row + i0, other + i0, i0, last, n, run);
      } else {
        prepare<Other, fresh, has_other, false, dir, oy>(row + i0, other + i0, i0, last, n, run);
      }
      chain_run<dir>(row + i0, n, run, chain);
      done += n;
    }
  }
};

}  // namespace vedm_rows
}  // namespace detail
}  // namespace topogrid

#endif
