#ifndef TOPOGRID_TESTS_LAYOUT_FIELDS_H
#define TOPOGRID_TESTS_LAYOUT_FIELDS_H
/* Every field of every record of topogrid.h, for layout_c.c and test_capi.cpp:
 * F(record, field) for a field, S(record) after a record's last field. */
/* clang-format off */
#define TOPOGRID_LAYOUT_FIELDS(F, S) \
  F(topogrid_grid, cells) \
  F(topogrid_grid, width) \
  F(topogrid_grid, height) \
  F(topogrid_grid, stride) \
  F(topogrid_grid, cell_type) \
  S(topogrid_grid) \
  F(topogrid_params, origin_x) \
  F(topogrid_params, origin_y) \
  F(topogrid_params, range_px) \
  F(topogrid_params, robot_radius_half_px) \
  F(topogrid_params, egvg_distance_half_px) \
  F(topogrid_params, all_occupied) \
  F(topogrid_params, threshold) \
  F(topogrid_params, has_unknown) \
  F(topogrid_params, unknown_value) \
  F(topogrid_params, unknown_policy) \
  F(topogrid_params, keep) \
  F(topogrid_params, merge_degree2) \
  F(topogrid_params, leaves) \
  F(topogrid_params, loop_min_chain) \
  F(topogrid_params, max_touched) \
  F(topogrid_params, cluster_l1) \
  F(topogrid_params, cluster_l1_off_axis) \
  F(topogrid_params, simd) \
  S(topogrid_params) \
  F(topogrid_workspace, width) \
  F(topogrid_workspace, height) \
  F(topogrid_workspace, reached) \
  F(topogrid_workspace, seeds) \
  F(topogrid_workspace, edge_pixels) \
  F(topogrid_workspace, box_x0) \
  F(topogrid_workspace, box_y0) \
  F(topogrid_workspace, box_x1) \
  F(topogrid_workspace, box_y1) \
  F(topogrid_workspace, simd_ran) \
  F(topogrid_workspace, storage_) \
  F(topogrid_workspace, capacity_cells_) \
  F(topogrid_workspace, bound_width_) \
  F(topogrid_workspace, bound_height_) \
  F(topogrid_workspace, origin_x_) \
  F(topogrid_workspace, origin_y_) \
  F(topogrid_workspace, robot_radius_half_px_) \
  F(topogrid_workspace, mode_) \
  F(topogrid_workspace, stage_) \
  F(topogrid_workspace, simd_) \
  S(topogrid_workspace) \
  F(topogrid_vertex, x_q4) \
  F(topogrid_vertex, y_q4) \
  F(topogrid_vertex, clearance2) \
  F(topogrid_vertex, pixel_count) \
  F(topogrid_vertex, degree) \
  S(topogrid_vertex) \
  F(topogrid_edge, a) \
  F(topogrid_edge, b) \
  F(topogrid_edge, length_q4) \
  F(topogrid_edge, min_clearance2) \
  F(topogrid_edge, first_pixel) \
  F(topogrid_edge, pixel_count) \
  S(topogrid_edge) \
  F(topogrid_pixel, x) \
  F(topogrid_pixel, y) \
  S(topogrid_pixel) \
  F(topogrid_graph, vertices) \
  F(topogrid_graph, vertex_count) \
  F(topogrid_graph, edges) \
  F(topogrid_graph, edge_count) \
  F(topogrid_graph, pixels) \
  F(topogrid_graph, pixel_count) \
  F(topogrid_graph, components) \
  F(topogrid_graph, cycles) \
  F(topogrid_graph, skeleton_components) \
  F(topogrid_graph, kept_pixels) \
  F(topogrid_graph, vertex_pixels) \
  F(topogrid_graph, segments) \
  F(topogrid_graph, pruned_dangling) \
  F(topogrid_graph, pruned_self_loops) \
  F(topogrid_graph, loops_kept) \
  F(topogrid_graph, pruned_multi) \
  F(topogrid_graph, pruned_leaves) \
  F(topogrid_graph, dropped_fragments) \
  F(topogrid_graph, merged_vertices) \
  F(topogrid_graph, joined_passages) \
  F(topogrid_graph, vertices_used) \
  F(topogrid_graph, edges_used) \
  F(topogrid_graph, pixels_used) \
  F(topogrid_graph, vertex_pixels_used) \
  F(topogrid_graph, queue_used) \
  F(topogrid_graph, truncated) \
  F(topogrid_graph, scans_ran) \
  S(topogrid_graph) \
  F(topogrid_pool_sizes, vertices) \
  F(topogrid_pool_sizes, edges) \
  F(topogrid_pool_sizes, pixels) \
  F(topogrid_pool_sizes, vertex_pixels) \
  F(topogrid_pool_sizes, queue) \
  S(topogrid_pool_sizes)
/* clang-format on */
#endif
