// Animated GIFs with giflib: frames mapped onto one fixed 256-colour palette (the painter's colours exactly, a
// 6 x 6 x 6 cube for the rest), looping.
#pragma once

#include <filesystem>
#include <vector>

#include "render/field_painter.hpp"

namespace render {

/// Writes `frames` (all of one size) as an animated GIF, `delay_cs` hundredths of a second each; throws
/// std::runtime_error naming the file on failure and std::invalid_argument on no frames or mixed sizes.
void write_gif(const std::vector<Image>& frames, const std::filesystem::path& path, int delay_cs);

/// Frames in a GIF file (for tests and checks); throws std::runtime_error when it cannot be read.
int gif_frame_count(const std::filesystem::path& path);

}  // namespace render
