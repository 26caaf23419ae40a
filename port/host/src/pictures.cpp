// Pictures a person can judge a skeleton by: the map in grey, the reached zone tinted blue,
// seeds orange, skeleton pixels pink (kept component darker), graph edges dark red, vertices
// as dots coloured by degree, the origin as a green cross.
#include <math.h>
#include <stdio.h>

#include "topogrid_host/image.h"
#include "topogrid_host/units.h"
#include "topogrid_host/outputs.h"

namespace topogrid_host {
namespace {

constexpr rgb8 seed_colour{235, 130, 30};
constexpr rgb8 skeleton_colour{250, 165, 200};
constexpr rgb8 kept_colour{225, 70, 150};
constexpr rgb8 graph_edge_colour{150, 0, 20};
constexpr rgb8 origin_colour{0, 150, 60};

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

struct canvas {
  picture& pic;
  void put(int32_t x, int32_t y, rgb8 c) {
    if (x < 0 || y < 0 || x >= pic.width || y >= pic.height) return;
    uint8_t* p =
        &pic.rgb[(static_cast<size_t>(y) * static_cast<size_t>(pic.width) + static_cast<size_t>(x)) * 3u];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
  // A map pixel as an s x s block.
  void block(int32_t mx, int32_t my, rgb8 c) {
    for (int32_t dy = 0; dy < pic.scale; ++dy)
      for (int32_t dx = 0; dx < pic.scale; ++dx) put(mx * pic.scale + dx, my * pic.scale + dy, c);
  }
  void disk(double cx, double cy, double r, rgb8 fill, rgb8 rim) {
    const int32_t x0 = static_cast<int32_t>(floor(cx - r - 1)), x1 = static_cast<int32_t>(ceil(cx + r + 1));
    const int32_t y0 = static_cast<int32_t>(floor(cy - r - 1)), y1 = static_cast<int32_t>(ceil(cy + r + 1));
    for (int32_t y = y0; y <= y1; ++y) {
      for (int32_t x = x0; x <= x1; ++x) {
        const double d = hypot(x + 0.5 - cx, y + 0.5 - cy);
        if (d <= r)
          put(x, y, fill);
        else if (d <= r + 1.0)
          put(x, y, rim);
      }
    }
  }
  void line(double ax, double ay, double bx, double by, rgb8 c) {
    const double len = hypot(bx - ax, by - ay);
    const int32_t steps = static_cast<int32_t>(ceil(len)) + 1;
    for (int32_t i = 0; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      put(static_cast<int32_t>(floor(ax + (bx - ax) * t)), static_cast<int32_t>(floor(ay + (by - ay) * t)),
          c);
    }
  }
};

// Centre of a map position (pixel units, integer = pixel centre) in picture coordinates.
double to_picture(double v, int32_t scale) {
  return (v + 0.5) * scale;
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

picture render_raster(const occupancy_map& map, const pipeline_output& run, int32_t scale) {
  picture pic;
  pic.scale = scale;
  pic.width = map.width * scale;
  pic.height = map.height * scale;
  pic.rgb.assign(static_cast<size_t>(pic.width) * static_cast<size_t>(pic.height) * 3u, 0);
  canvas c{pic};
  for (int32_t y = 0; y < map.height; ++y) {
    for (int32_t x = 0; x < map.width; ++x) {
      const uint8_t f = run.ws.flags_at(x, y);
      rgb8 col = map_grey(map.at(x, y));
      if (f & topogrid::flag::reached) col = tint_reached(col);
      if (f & topogrid::flag::seed) col = seed_colour;
      if (f & topogrid::flag::edge) col = (f & topogrid::flag::graph_keep) ? kept_colour : skeleton_colour;
      c.block(x, y, col);
    }
  }
  return pic;
}

picture render_png_picture(const occupancy_map& map, const pipeline_output& run) {
  picture pic = render_raster(map, run, picture_scale(map));
  canvas c{pic};
  const int32_t s = pic.scale;
  for (const topogrid::graph_edge& e : run.edges) {
    for (uint32_t k = 0; k < e.pixel_count; ++k) {
      const topogrid::graph_pixel& p = run.pixels[e.first_pixel + k];
      c.block(p.x, p.y, graph_edge_colour);
    }
    // The chain stops at the vertex zones: join its ends to the vertex centres.
    if (e.pixel_count == 0) continue;
    const topogrid::graph_pixel& first = run.pixels[e.first_pixel];
    const topogrid::graph_pixel& last = run.pixels[e.first_pixel + e.pixel_count - 1];
    const topogrid::graph_vertex& a = run.vertices[e.a];
    const topogrid::graph_vertex& b = run.vertices[e.b];
    c.line(to_picture(q4_to_px(a.x_q4), s), to_picture(q4_to_px(a.y_q4), s), to_picture(first.x, s),
           to_picture(first.y, s), graph_edge_colour);
    c.line(to_picture(last.x, s), to_picture(last.y, s), to_picture(q4_to_px(b.x_q4), s),
           to_picture(q4_to_px(b.y_q4), s), graph_edge_colour);
  }
  const double radius = 1.5 + s;
  for (const topogrid::graph_vertex& v : run.vertices)
    c.disk(to_picture(q4_to_px(v.x_q4), s), to_picture(q4_to_px(v.y_q4), s), radius, degree_colour(v.degree),
           {0, 0, 0});
  const double ox = to_picture(run.params.origin_x, s), oy = to_picture(run.params.origin_y, s);
  const double arm = 4.0 * s + 3.0;
  for (int d = -1; d <= 1; ++d) {  // a cross three pixels thick
    c.line(ox - arm, oy + d, ox + arm, oy + d, origin_colour);
    c.line(ox + d, oy - arm, ox + d, oy + arm, origin_colour);
  }
  return pic;
}

namespace {

std::string base64(const std::string& bytes) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v =
        (uint32_t(uint8_t(bytes[i])) << 16) | (uint32_t(uint8_t(bytes[i + 1])) << 8) | uint8_t(bytes[i + 2]);
    out += digits[v >> 18];
    out += digits[(v >> 12) & 63];
    out += digits[(v >> 6) & 63];
    out += digits[v & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const uint32_t v =
        (uint32_t(uint8_t(bytes[i])) << 16) | (two ? uint32_t(uint8_t(bytes[i + 1])) << 8 : 0u);
    out += digits[v >> 18];
    out += digits[(v >> 12) & 63];
    out += two ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string hex(rgb8 c) {
  char buf[8];
  snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

std::string num(double v) {
  char buf[32];
  snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::string svg_picture(const occupancy_map& map, const pipeline_output& run) {
  const int32_t s = picture_scale(map);
  const picture raster = render_raster(map, run, s);
  result<std::string> png = encode_png_rgb(raster.width, raster.height, raster.rgb);
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"" +
         std::to_string(raster.width) + "\" height=\"" + std::to_string(raster.height) + "\" viewBox=\"0 0 " +
         std::to_string(raster.width) + " " + std::to_string(raster.height) + "\">\n";
  svg +=
      "<!-- topogrid: map grey, reached zone blue, seeds orange, skeleton pink (kept darker), graph edges "
      "dark red, "
      "vertices by degree (1 yellow, 2 green, 3 blue, 4+ purple), origin green cross -->\n";
  if (png.ok())
    svg += "<image x=\"0\" y=\"0\" width=\"" + std::to_string(raster.width) + "\" height=\"" +
           std::to_string(raster.height) +
           "\" style=\"image-rendering:pixelated\" xlink:href=\"data:image/png;base64," + base64(png.value) +
           "\"/>\n";
  svg += "<g fill=\"none\" stroke=\"" + hex(graph_edge_colour) + "\" stroke-width=\"" + num(0.6 * s + 0.6) +
         "\" stroke-linejoin=\"round\">\n";
  for (size_t i = 0; i < run.edges.size(); ++i) {
    const topogrid::graph_edge& e = run.edges[i];
    const topogrid::graph_vertex& a = run.vertices[e.a];
    const topogrid::graph_vertex& b = run.vertices[e.b];
    std::string points = num(to_picture(q4_to_px(a.x_q4), s)) + "," + num(to_picture(q4_to_px(a.y_q4), s));
    for (uint32_t k = 0; k < e.pixel_count; ++k) {
      const topogrid::graph_pixel& p = run.pixels[e.first_pixel + k];
      points += " " + num(to_picture(p.x, s)) + "," + num(to_picture(p.y, s));
    }
    points += " " + num(to_picture(q4_to_px(b.x_q4), s)) + "," + num(to_picture(q4_to_px(b.y_q4), s));
    svg += "<polyline id=\"e" + std::to_string(i) + "\" points=\"" + points + "\"/>\n";
  }
  svg += "</g>\n<g stroke=\"#000\" stroke-width=\"1\">\n";
  for (size_t i = 0; i < run.vertices.size(); ++i) {
    const topogrid::graph_vertex& v = run.vertices[i];
    svg += "<circle id=\"v" + std::to_string(i) + "\" cx=\"" + num(to_picture(q4_to_px(v.x_q4), s)) +
           "\" cy=\"" + num(to_picture(q4_to_px(v.y_q4), s)) + "\" r=\"" + num(1.5 + s) + "\" fill=\"" +
           hex(degree_colour(v.degree)) + "\"/>\n";
  }
  const double ox = to_picture(run.params.origin_x, s), oy = to_picture(run.params.origin_y, s),
               arm = 4.0 * s + 3.0;
  svg += "</g>\n<path d=\"M" + num(ox - arm) + "," + num(oy) + " H" + num(ox + arm) + " M" + num(ox) + "," +
         num(oy - arm) + " V" + num(oy + arm) + "\" stroke=\"" + hex(origin_colour) +
         "\" stroke-width=\"3\"/>\n</svg>\n";
  return svg;
}

}  // namespace topogrid_host
