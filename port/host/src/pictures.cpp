// Pictures a person can judge a skeleton by, drawn with cairo (Debian's libcairo2-dev) so the
// PNG and the SVG come from the same drawing code, antialiased: the map in grey, the reached
// zone tinted blue, seeds orange, skeleton pixels pink (kept component darker) as a raster of
// map pixels; over it the graph edges dark red, vertices as dots coloured by degree, the
// origin as a green cross; below the map a legend of every colour (with the counts) and a
// scale bar in metres (pixels for a plain image).
#include <cairo-svg.h>
#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <memory>

#include "topogrid_host/image.h"
#include "topogrid_host/outputs.h"
#include "topogrid_host/units.h"

namespace topogrid_host {
namespace {

constexpr rgb8 seed_colour{235, 130, 30};
constexpr rgb8 skeleton_colour{250, 165, 200};
constexpr rgb8 kept_colour{225, 70, 150};
constexpr rgb8 graph_edge_colour{150, 0, 20};
constexpr rgb8 origin_colour{0, 150, 60};
constexpr rgb8 route_colour{0, 150, 200};  // the Nav2 route's straight segments (--geojson)
constexpr rgb8 free_grey{245, 245, 245};
constexpr rgb8 legend_paper{255, 255, 255};
constexpr rgb8 ink{0, 0, 0};

rgb8 map_grey(int8_t v) {
  if (v < 0) return {175, 175, 175};                          // unknown
  const uint8_t g = static_cast<uint8_t>(245 - v * 21 / 10);  // 0 free -> 245, 100 occupied -> 35
  return {g, g, g};
}

rgb8 tint_reached(rgb8 c) {
  return {static_cast<uint8_t>((c.r + 165) / 2), static_cast<uint8_t>((c.g + 205) / 2),
          static_cast<uint8_t>((c.b + 255) / 2)};
}

// Picture scale: small maps are enlarged so a vertex dot does not hide its neighbourhood.
int32_t picture_scale(const occupancy_map& map) {
  const int32_t side = map.width > map.height ? map.width : map.height;
  const int32_t s = 1200 / (side > 0 ? side : 1);
  return s < 1 ? 1 : s > 4 ? 4 : s;
}

// Centre of a map position (pixel units, integer = pixel centre) in picture coordinates.
double to_picture(double v, int32_t scale) {
  return (v + 0.5) * scale;
}

void set_colour(cairo_t* cr, rgb8 c) {
  cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

using surface_ptr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using context_ptr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

// The map layers (grey map, zone, seeds, skeleton), `scale` x `scale` pixels per map pixel,
// written straight into the top rows of a cairo image surface (xRGB words, native order).
void paint_map_layers(cairo_surface_t* surface, const occupancy_map& map, const pipeline_output& run,
                      int32_t scale) {
  cairo_surface_flush(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  const size_t stride = static_cast<size_t>(cairo_image_surface_get_stride(surface));
  for (int32_t y = 0; y < map.height; ++y) {
    uint32_t* first =
        reinterpret_cast<uint32_t*>(data + static_cast<size_t>(y) * static_cast<size_t>(scale) * stride);
    for (int32_t x = 0; x < map.width; ++x) {
      const uint8_t f = run.ws.flags_at(x, y);
      rgb8 c = map_grey(map.at(x, y));
      if (f & topogrid::flag::reached) c = tint_reached(c);
      if (f & topogrid::flag::seed) c = seed_colour;
      if (f & topogrid::flag::edge) c = (f & topogrid::flag::graph_keep) ? kept_colour : skeleton_colour;
      const uint32_t word = (uint32_t(c.r) << 16) | (uint32_t(c.g) << 8) | c.b;
      for (int32_t dx = 0; dx < scale; ++dx) first[x * scale + dx] = word;
    }
    for (int32_t dy = 1; dy < scale; ++dy)  // the other rows of the block repeat the first
      memcpy(data + (static_cast<size_t>(y) * static_cast<size_t>(scale) + static_cast<size_t>(dy)) * stride,
             first, static_cast<size_t>(map.width) * static_cast<size_t>(scale) * 4u);
  }
  cairo_surface_mark_dirty(surface);
}

// ---- the legend: entries laid out in rows under the map, then the scale bar ----

struct legend_entry {
  enum shape { square, line, disk, cross } kind;
  rgb8 colour;
  std::string label;
};

struct layout {
  int32_t scale = 1;
  int32_t map_width = 0, map_height = 0;  // the map area, picture pixels
  int32_t width = 0, height = 0;          // the whole picture
  double font = 13, row = 20, pad = 8;
  std::vector<legend_entry> entries;
  std::vector<std::pair<double, double>> at;  // each entry's top-left corner
  std::string title;
  double scale_bar_px = 0;  // picture pixels
  std::string scale_label;
  double scale_x = 0, scale_y = 0;
};

std::string count_text(const char* what, size_t n) {
  return std::string(what) + " (" + std::to_string(n) + ")";
}

std::vector<legend_entry> legend_entries(const pipeline_output& run, const route_graph* route) {
  size_t by_degree[5] = {0, 0, 0, 0, 0};
  for (const topogrid::graph_vertex& v : run.vertices) ++by_degree[v.degree < 4 ? v.degree : 4];
  // The map's own greys first: without them a reader cannot tell unknown from the reached tint.
  std::vector<legend_entry> e = {
      {legend_entry::square, map_grey(0), "free"},
      {legend_entry::square, map_grey(-1), "unknown"},
      {legend_entry::square, map_grey(100), "occupied"},
      {legend_entry::square, tint_reached(free_grey), "reached zone"},
      {legend_entry::square, seed_colour, "seeds"},
      {legend_entry::square, skeleton_colour, "skeleton"},
      {legend_entry::square, kept_colour, "kept skeleton"},
      {legend_entry::line, graph_edge_colour, count_text("graph edges", run.edges.size())},
  };
  if (by_degree[0]) e.push_back({legend_entry::disk, degree_colour(0), count_text("degree 0", by_degree[0])});
  e.push_back({legend_entry::disk, degree_colour(1), count_text("degree 1", by_degree[1])});
  e.push_back({legend_entry::disk, degree_colour(2), count_text("degree 2", by_degree[2])});
  e.push_back({legend_entry::disk, degree_colour(3), count_text("degree 3", by_degree[3])});
  e.push_back({legend_entry::disk, degree_colour(4), count_text("degree 4+", by_degree[4])});
  e.push_back({legend_entry::cross, origin_colour, "origin"});
  if (route) {
    e.push_back({legend_entry::line, route_colour, count_text("route segments", route->segments.size())});
    e.push_back({legend_entry::disk, route_colour,
                 count_text("route nodes", route->nodes.size() - run.vertices.size()) + " between vertices"});
  }
  return e;
}

// 1, 2 or 5 times a power of ten, at most `limit`.
double nice_length(double limit) {
  const double p = pow(10.0, floor(log10(limit)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= limit) return m * p;
  return p;
}

std::string length_label(double v, const char* unit) {
  char buf[48];
  snprintf(buf, sizeof buf, v >= 1 ? "%.0f %s" : "%g %s", v, unit);
  return buf;
}

layout make_layout(cairo_t* measure, const occupancy_map& map, const pipeline_output& run,
                   const route_graph* route) {
  layout L;
  L.scale = picture_scale(map);
  L.map_width = map.width * L.scale;
  L.map_height = map.height * L.scale;
  L.width = L.map_width < 360 ? 360 : L.map_width;  // room for the legend under a narrow map
  L.font = L.width >= 900 ? 15 : 12;
  L.row = L.font * 1.6;
  L.pad = L.font * 0.6;
  L.entries = legend_entries(run, route);
  cairo_select_font_face(measure, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(measure, L.font);

  const double robot_px = run.params.robot_radius_half_px / 2.0;
  char d[96];
  if (map.has_world())
    snprintf(d, sizeof d, "robot radius D = %.2f m (%.1f px), %.3g m/px", robot_px * *map.resolution,
             robot_px, *map.resolution);
  else
    snprintf(d, sizeof d, "robot radius D = %.1f px", robot_px);
  L.title = d;

  // Entries flow left to right, wrapping; the first row is the title line.
  double x = L.pad, y = L.map_height + L.pad + L.row;
  const double swatch = L.font;
  for (const legend_entry& e : L.entries) {
    cairo_text_extents_t t;
    cairo_text_extents(measure, e.label.c_str(), &t);
    const double w = swatch + L.font * 0.5 + t.x_advance + L.font * 1.2;
    if (x + w > L.width - L.pad && x > L.pad) {
      x = L.pad;
      y += L.row;
    }
    L.at.push_back({x, y});
    x += w;
  }
  // The scale bar on its own row: a quarter of the width at most, in map units.
  const double unit_px = map.has_world() ? L.scale / *map.resolution : L.scale;  // picture px per m (or px)
  const double bar_units = nice_length((L.width / 4.0) / unit_px);
  L.scale_bar_px = bar_units * unit_px;
  L.scale_label = length_label(bar_units, map.has_world() ? "m" : "px");
  L.scale_x = L.pad;
  L.scale_y = y + L.row;
  L.height = static_cast<int32_t>(ceil(L.scale_y + L.row + L.pad));
  return L;
}

void draw_entry(cairo_t* cr, const layout& L, const legend_entry& e, double x, double y) {
  const double s = L.font, cy = y + s / 2;
  cairo_new_path(cr);  // the previous label left a current point: no line from it
  switch (e.kind) {
    case legend_entry::square:
      cairo_rectangle(cr, floor(x), floor(y), s, s);
      set_colour(cr, e.colour);
      cairo_fill_preserve(cr);
      set_colour(cr, {90, 90, 90});
      cairo_set_line_width(cr, 1);
      cairo_stroke(cr);
      break;
    case legend_entry::line:
      cairo_rectangle(cr, floor(x), floor(cy) - 1, s, 3);
      set_colour(cr, e.colour);
      cairo_fill(cr);
      break;
    case legend_entry::disk:
      cairo_arc(cr, x + s / 2, cy, s / 2, 0, 2 * M_PI);
      set_colour(cr, e.colour);
      cairo_fill_preserve(cr);
      set_colour(cr, ink);
      cairo_set_line_width(cr, 1);
      cairo_stroke(cr);
      break;
    case legend_entry::cross:
      set_colour(cr, e.colour);
      cairo_rectangle(cr, floor(x), floor(cy) - 1, s, 3);
      cairo_rectangle(cr, floor(x + s / 2) - 1, floor(y), 3, s);
      cairo_fill(cr);
      break;
  }
  set_colour(cr, ink);
  cairo_move_to(cr, x + s * 1.5, y + s * 0.85);
  cairo_show_text(cr, e.label.c_str());
}

void draw_legend(cairo_t* cr, const layout& L) {
  cairo_rectangle(cr, 0, L.map_height, L.width, L.height - L.map_height);
  set_colour(cr, legend_paper);
  cairo_fill(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, L.font);
  set_colour(cr, ink);
  cairo_move_to(cr, L.pad, L.map_height + L.pad + L.font * 0.85);
  cairo_show_text(cr, L.title.c_str());
  for (size_t i = 0; i < L.entries.size(); ++i)
    draw_entry(cr, L, L.entries[i], L.at[i].first, L.at[i].second);
  // Scale bar: a black bar with end ticks, the length above its right end.
  const double x0 = floor(L.scale_x), y0 = floor(L.scale_y + L.font * 0.6);
  set_colour(cr, ink);
  cairo_rectangle(cr, x0, y0, round(L.scale_bar_px), 4);
  cairo_rectangle(cr, x0, y0 - 5, 2, 9);
  cairo_rectangle(cr, x0 + round(L.scale_bar_px) - 2, y0 - 5, 2, 9);
  cairo_fill(cr);
  cairo_move_to(cr, x0 + round(L.scale_bar_px) + L.font * 0.6, y0 + 5);
  cairo_show_text(cr, L.scale_label.c_str());
}

// The graph over the map layers: edges from vertex centre through the pixels to vertex centre.
void draw_graph(cairo_t* cr, const layout& L, const pipeline_output& run) {
  const int32_t s = L.scale;
  set_colour(cr, graph_edge_colour);
  cairo_set_line_width(cr, 0.6 * s + 0.6);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const topogrid::graph_edge& e : run.edges) {
    const topogrid::graph_vertex& a = run.vertices[e.a];
    const topogrid::graph_vertex& b = run.vertices[e.b];
    cairo_move_to(cr, to_picture(q4_to_px(a.x_q4), s), to_picture(q4_to_px(a.y_q4), s));
    for (uint32_t k = 0; k < e.pixel_count; ++k) {
      const topogrid::graph_pixel& p = run.pixels[e.first_pixel + k];
      cairo_line_to(cr, to_picture(p.x, s), to_picture(p.y, s));
    }
    cairo_line_to(cr, to_picture(q4_to_px(b.x_q4), s), to_picture(q4_to_px(b.y_q4), s));
    cairo_stroke(cr);
  }
  const double radius = 1.5 + s;
  cairo_set_line_width(cr, 1);
  for (const topogrid::graph_vertex& v : run.vertices) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, to_picture(q4_to_px(v.x_q4), s), to_picture(q4_to_px(v.y_q4), s), radius, 0, 2 * M_PI);
    set_colour(cr, degree_colour(v.degree));
    cairo_fill_preserve(cr);
    set_colour(cr, ink);
    cairo_stroke(cr);
  }
  // The origin: a green cross with a white halo, visible on any colour.
  const double ox = to_picture(run.params.origin_x, s), oy = to_picture(run.params.origin_y, s);
  const double arm = 4.0 * s + 3.0;
  cairo_move_to(cr, ox - arm, oy);
  cairo_line_to(cr, ox + arm, oy);
  cairo_move_to(cr, ox, oy - arm);
  cairo_line_to(cr, ox, oy + arm);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 5);
  cairo_stroke_preserve(cr);
  set_colour(cr, origin_colour);
  cairo_set_line_width(cr, 3);
  cairo_stroke(cr);
}

// The route's straight segments over the graph, and its intermediate nodes as small disks.
void draw_route(cairo_t* cr, const layout& L, const route_graph& route) {
  const int32_t s = L.scale;
  set_colour(cr, route_colour);
  cairo_set_line_width(cr, 0.4 * s + 0.6);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const route_segment& seg : route.segments) {
    const route_node& a = route.nodes[seg.a];
    const route_node& b = route.nodes[seg.b];
    cairo_move_to(cr, to_picture(a.x, s), to_picture(a.y, s));
    cairo_line_to(cr, to_picture(b.x, s), to_picture(b.y, s));
    cairo_stroke(cr);
  }
  for (const route_node& n : route.nodes) {
    if (n.vertex != route_no_vertex) continue;
    cairo_new_sub_path(cr);
    cairo_arc(cr, to_picture(n.x, s), to_picture(n.y, s), 0.8 + 0.5 * s, 0, 2 * M_PI);
    cairo_fill(cr);
  }
}

// Everything drawn over the map layers: white beside a narrow map, the graph, the legend.
void draw_over_map(cairo_t* cr, const layout& L, const pipeline_output& run, const route_graph* route) {
  if (L.width > L.map_width) {
    cairo_rectangle(cr, L.map_width, 0, L.width - L.map_width, L.map_height);
    set_colour(cr, legend_paper);
    cairo_fill(cr);
  }
  draw_graph(cr, L, run);
  if (route) draw_route(cr, L, *route);
  draw_legend(cr, L);
}

// cairo's text keeps fonts (and fontconfig's patterns) in static caches for the life of the
// process, which a leak checker (LeakSanitizer in the host-debug preset) reports at exit:
// they are released then, once the pictures are written.
void release_font_caches() {
  cairo_debug_reset_static_data();
  FcFini();
}

layout measured_layout(const occupancy_map& map, const pipeline_output& run, const route_graph* route) {
  static const bool registered = atexit(release_font_caches) == 0;
  (void)registered;
  const surface_ptr scratch(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1), cairo_surface_destroy);
  const context_ptr cr(cairo_create(scratch.get()), cairo_destroy);
  return make_layout(cr.get(), map, run, route);
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

rgb8 degree_colour(uint32_t degree) {
  switch (degree) {
    case 0:
      return {120, 120, 120};
    case 1:
      return {250, 200, 0};
    case 2:
      return {0, 170, 0};
    case 3:
      return {0, 90, 255};
    default:
      return {170, 0, 210};
  }
}

picture render_png_picture(const occupancy_map& map, const pipeline_output& run, const route_graph* route) {
  const layout L = measured_layout(map, run, route);
  const surface_ptr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, L.width, L.height),
                            cairo_surface_destroy);
  paint_map_layers(surface.get(), map, run, L.scale);
  {
    const context_ptr cr(cairo_create(surface.get()), cairo_destroy);
    draw_over_map(cr.get(), L, run, route);
  }
  cairo_surface_flush(surface.get());
  picture pic;
  pic.width = L.width;
  pic.height = L.height;
  pic.scale = L.scale;
  pic.map_height = L.map_height;
  pic.rgb.resize(static_cast<size_t>(L.width) * static_cast<size_t>(L.height) * 3u);
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  uint8_t* out = pic.rgb.data();
  for (int32_t y = 0; y < L.height; ++y) {
    const uint32_t* row =
        reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * static_cast<size_t>(stride));
    for (int32_t x = 0; x < L.width; ++x) {
      *out++ = static_cast<uint8_t>(row[x] >> 16);
      *out++ = static_cast<uint8_t>(row[x] >> 8);
      *out++ = static_cast<uint8_t>(row[x]);
    }
  }
  return pic;
}

std::string svg_picture(const occupancy_map& map, const pipeline_output& run, const route_graph* route) {
  const layout L = measured_layout(map, run, route);
  std::string svg;
  {
    const surface_ptr surface(cairo_svg_surface_create_for_stream(append_to_string, &svg, L.width, L.height),
                              cairo_surface_destroy);
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);  // as the PNG: 1 unit = 1 pixel
    // The map layers enlarged before cairo embeds them: SVG viewers would smooth a scaled
    // image (cairo writes no image-rendering hint), and map pixels must stay square.
    const surface_ptr layers(cairo_image_surface_create(CAIRO_FORMAT_RGB24, L.map_width, L.map_height),
                             cairo_surface_destroy);
    paint_map_layers(layers.get(), map, run, L.scale);
    const context_ptr cr(cairo_create(surface.get()), cairo_destroy);
    cairo_set_source_surface(cr.get(), layers.get(), 0, 0);
    cairo_rectangle(cr.get(), 0, 0, L.map_width, L.map_height);
    cairo_fill(cr.get());
    draw_over_map(cr.get(), L, run, route);
    cairo_show_page(cr.get());
  }  // the surface writes its last bytes when destroyed
  return svg;
}

}  // namespace topogrid_host
