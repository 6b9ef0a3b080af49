// Paints scenes with Cairo into RGB images: the region's lines, keepers blue and takers red with their numbers and
// body directions, the ball white with its trail, a believed world hollow, the caption.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/scene.hpp"

namespace render {

/// Colours (0xRRGGBB) the painter uses: tests find the objects by them.
inline constexpr std::uint32_t kGrass = 0x1e7828;
inline constexpr std::uint32_t kLine = 0xebebeb;
inline constexpr std::uint32_t kKeeper = 0x285ae6;
inline constexpr std::uint32_t kTaker = 0xdc2828;
inline constexpr std::uint32_t kBall = 0xffffff;
inline constexpr std::uint32_t kTrail = 0xc8c864;
inline constexpr std::uint32_t kBelief = 0xffd200;

/// Size and scale of a picture.
struct View {
  double pixels_per_m = 20.0;
  double margin_m = 3.0;  ///< grass around the region
  int caption_px = 22;    ///< a band above the field for the caption (0: none)
};

/// An RGB image, row-major, 3 bytes a pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  /// The pixel at (x, y) as 0xRRGGBB.
  std::uint32_t at(int x, int y) const;
};

/// Pixel of a field point in a picture of `scene` under `view` (x right, y down, as rcssserver's monitors draw).
Vec2 to_pixel(const Scene& scene, const View& view, Vec2 field_m);

/// Paints `scene`.
Image paint(const Scene& scene, const View& view);
/// Several pictures side by side in one image, `columns` a row (a strip of an episode).
Image tile(const std::vector<Image>& images, int columns);
/// Writes a PNG; throws std::runtime_error naming the file on failure.
void write_png(const Image& image, const std::filesystem::path& path);

}  // namespace render
