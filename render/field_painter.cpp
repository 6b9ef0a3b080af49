// Cairo painting of keepaway scenes, PNG output.
#include "render/field_painter.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace render {

namespace {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void set_colour(cairo_t* cr, std::uint32_t rgb, double alpha = 1.0) {
  cairo_set_source_rgba(cr, ((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0, alpha);
}

Image from_surface(cairo_surface_t* s) {
  cairo_surface_flush(s);
  Image img;
  img.width = cairo_image_surface_get_width(s);
  img.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  img.rgb.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 3);
  for (int y = 0; y < img.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < img.width; ++x) {
      const std::uint32_t p = row[x];  // CAIRO_FORMAT_RGB24: 0x00RRGGBB in native order
      auto* out =
          &img.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) *
                   3];
      out[0] = static_cast<std::uint8_t>(p >> 16);
      out[1] = static_cast<std::uint8_t>(p >> 8);
      out[2] = static_cast<std::uint8_t>(p);
    }
  }
  return img;
}

SurfacePtr to_surface(const Image& img) {
  SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, img.width, img.height), &cairo_surface_destroy);
  cairo_surface_flush(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  unsigned char* data = cairo_image_surface_get_data(s.get());
  for (int y = 0; y < img.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < img.width; ++x) row[x] = img.at(x, y);
  }
  cairo_surface_mark_dirty(s.get());
  return s;
}

void disk(cairo_t* cr, Vec2 c, double r, std::uint32_t colour) {
  set_colour(cr, colour);
  cairo_arc(cr, c.x, c.y, r, 0, 2 * M_PI);
  cairo_fill(cr);
}

void text(cairo_t* cr, Vec2 at, const std::string& s, double size, std::uint32_t colour) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, size);
  set_colour(cr, colour);
  cairo_move_to(cr, at.x, at.y);
  cairo_show_text(cr, s.c_str());
}

}  // namespace

std::uint32_t Image::at(int x, int y) const {
  const auto* p =
      &rgb.at((static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3);
  return (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
}

Vec2 to_pixel(const Scene& scene, const View& view, Vec2 f) {
  return {(f.x + scene.region_length_m / 2 + view.margin_m) * view.pixels_per_m,
          view.caption_px + (f.y + scene.region_width_m / 2 + view.margin_m) * view.pixels_per_m};
}

Image paint(const Scene& scene, const View& view) {
  const int w = static_cast<int>(std::lround((scene.region_length_m + 2 * view.margin_m) * view.pixels_per_m));
  const int h =
      view.caption_px + static_cast<int>(std::lround((scene.region_width_m + 2 * view.margin_m) * view.pixels_per_m));
  if (w < 1 || h < 1 || w > 20000 || h > 20000) throw std::invalid_argument("render: picture size out of range");
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h), &cairo_surface_destroy);
  ContextPtr ctx(cairo_create(surface.get()), &cairo_destroy);
  cairo_t* cr = ctx.get();
  // No antialiasing: every pixel has one of the painter's colours, so GIFs keep them exactly and tests can find them.
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  set_colour(cr, kGrass);
  cairo_paint(cr);
  if (view.caption_px > 0) {
    set_colour(cr, 0x000000);
    cairo_rectangle(cr, 0, 0, w, view.caption_px);
    cairo_fill(cr);
    text(cr, {6, view.caption_px - 6.0}, scene.caption + (scene.ended.empty() ? "" : "  ended: " + scene.ended),
         view.caption_px * 0.62, kLine);
  }
  const double s = view.pixels_per_m;
  // The region.
  const Vec2 tl = to_pixel(scene, view, {-scene.region_length_m / 2, -scene.region_width_m / 2});
  set_colour(cr, kLine);
  cairo_set_line_width(cr, std::max(1.0, 0.08 * s));
  cairo_rectangle(cr, tl.x, tl.y, scene.region_length_m * s, scene.region_width_m * s);
  cairo_stroke(cr);
  // The ball's trail.
  if (scene.ball_trail.size() > 1) {
    set_colour(cr, kTrail, 0.8);
    cairo_set_line_width(cr, std::max(1.0, 0.1 * s));
    const Vec2 p0 = to_pixel(scene, view, scene.ball_trail.front());
    cairo_move_to(cr, p0.x, p0.y);
    for (const Vec2& b : scene.ball_trail) {
      const Vec2 p = to_pixel(scene, view, b);
      cairo_line_to(cr, p.x, p.y);
    }
    const Vec2 pb = to_pixel(scene, view, scene.ball);
    cairo_line_to(cr, pb.x, pb.y);
    cairo_stroke(cr);
  }
  const double r = std::max(3.0, 0.55 * s);
  for (const auto& p : scene.players) {
    const Vec2 c = to_pixel(scene, view, p.pos);
    const std::uint32_t colour = p.keeper ? kKeeper : kTaker;
    disk(cr, c, r, colour);
    const double a = p.body_deg * M_PI / 180.0;
    set_colour(cr, colour);
    cairo_set_line_width(cr, std::max(1.0, 0.12 * s));
    cairo_move_to(cr, c.x, c.y);
    cairo_line_to(cr, c.x + 2.0 * r * std::cos(a), c.y + 2.0 * r * std::sin(a));
    cairo_stroke(cr);
    text(cr, {c.x + r, c.y - r}, std::to_string(p.unum), std::max(8.0, 0.7 * s), kLine);
  }
  if (scene.belief) {
    set_colour(cr, kBelief);
    cairo_set_line_width(cr, std::max(1.0, 0.08 * s));
    auto hollow = [&](Vec2 believed, std::optional<Vec2> truth, double radius) {
      const Vec2 c = to_pixel(scene, view, believed);
      cairo_new_sub_path(cr);
      cairo_arc(cr, c.x, c.y, radius, 0, 2 * M_PI);
      cairo_stroke(cr);
      if (truth) {
        const Vec2 t = to_pixel(scene, view, *truth);
        cairo_move_to(cr, c.x, c.y);
        cairo_line_to(cr, t.x, t.y);
        cairo_stroke(cr);
      }
    };
    if (scene.belief->ball) hollow(*scene.belief->ball, scene.ball, std::max(2.5, 0.4 * s));
    for (const auto& b : scene.belief->players) {
      std::optional<Vec2> truth;
      for (const auto& p : scene.players) {
        if (p.keeper == b.keeper && p.unum == b.unum) truth = p.pos;
      }
      hollow(b.pos, truth, r + 1.5);
    }
  }
  disk(cr, to_pixel(scene, view, scene.ball), std::max(2.0, 0.35 * s), kBall);
  return from_surface(surface.get());
}

Image tile(const std::vector<Image>& images, int columns) {
  if (images.empty() || columns < 1) throw std::invalid_argument("render: nothing to tile");
  const int cw = images.front().width, ch = images.front().height;
  const int n = static_cast<int>(images.size());
  const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  Image out;
  out.width = cols * cw;
  out.height = rows * ch;
  out.rgb.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3, 0);
  for (int i = 0; i < n; ++i) {
    const Image& img = images[static_cast<std::size_t>(i)];
    if (img.width != cw || img.height != ch) throw std::invalid_argument("render: tiles of different sizes");
    const int ox = (i % cols) * cw, oy = (i / cols) * ch;
    for (int y = 0; y < ch; ++y) {
      std::copy_n(&img.rgb[static_cast<std::size_t>(y) * static_cast<std::size_t>(cw) * 3],
                  static_cast<std::size_t>(cw) * 3,
                  &out.rgb[(static_cast<std::size_t>(oy + y) * static_cast<std::size_t>(out.width) +
                            static_cast<std::size_t>(ox)) *
                           3]);
    }
  }
  return out;
}

void write_png(const Image& image, const std::filesystem::path& path) {
  SurfacePtr s = to_surface(image);
  const cairo_status_t st = cairo_surface_write_to_png(s.get(), path.c_str());
  if (st != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("render: cannot write " + path.string() + ": " + cairo_status_to_string(st));
  }
}

}  // namespace render
