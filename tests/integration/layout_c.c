/* The C compiler's view of every C API record: offset and size of each field, and the size of
 * each record. test_capi.cpp compares it with the C++ compiler's view of the same header, so
 * a C build that lays the structs out differently from the library (packing, enum size) fails
 * a test instead of corrupting memory. */
#include <stddef.h>

#include "layout_fields.h"
#include "topogrid.h"

#define TOPOGRID_LAYOUT_ENTRY(record, field) offsetof(record, field), sizeof(((record*)0)->field),
#define TOPOGRID_LAYOUT_SIZE(record) sizeof(record), 0,
const size_t topogrid_c_layout[] = {TOPOGRID_LAYOUT_FIELDS(TOPOGRID_LAYOUT_ENTRY, TOPOGRID_LAYOUT_SIZE) 0};
const size_t topogrid_c_layout_count = sizeof topogrid_c_layout / sizeof topogrid_c_layout[0] - 1;
