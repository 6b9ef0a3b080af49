// Animated GIF output through giflib.
#include "render/gif_writer.hpp"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace render {

namespace {

constexpr std::array<std::uint32_t, 8> kExact = {kGrass, kLine, kKeeper, kTaker, kBall, kTrail, kBelief, 0x000000};

std::vector<GifColorType> palette() {
  std::vector<GifColorType> p;
  for (int r = 0; r < 6; ++r)
    for (int g = 0; g < 6; ++g)
      for (int b = 0; b < 6; ++b) {
        p.push_back(
            {static_cast<GifByteType>(r * 51), static_cast<GifByteType>(g * 51), static_cast<GifByteType>(b * 51)});
      }
  for (std::uint32_t c : kExact) {
    p.push_back({static_cast<GifByteType>(c >> 16), static_cast<GifByteType>(c >> 8), static_cast<GifByteType>(c)});
  }
  while (p.size() < 256) p.push_back({0, 0, 0});
  return p;
}

GifByteType index_of(std::uint32_t rgb) {
  for (std::size_t i = 0; i < kExact.size(); ++i) {
    if (kExact[i] == rgb) return static_cast<GifByteType>(216 + i);
  }
  auto q = [](std::uint32_t c) { return static_cast<int>(std::lround((c & 0xff) / 51.0)); };
  return static_cast<GifByteType>(q(rgb >> 16) * 36 + q(rgb >> 8) * 6 + q(rgb));
}

[[noreturn]] void gif_fail(const std::filesystem::path& path, const char* what, int error) {
  throw std::runtime_error("render: " + path.string() + ": " + what + " (" + GifErrorString(error) + ")");
}

}  // namespace

void write_gif(const std::vector<Image>& frames, const std::filesystem::path& path, int delay_cs) {
  if (frames.empty()) throw std::invalid_argument("render: a GIF needs at least one frame");
  const int w = frames.front().width, h = frames.front().height;
  for (const auto& f : frames) {
    if (f.width != w || f.height != h) throw std::invalid_argument("render: GIF frames of different sizes");
  }
  int error = 0;
  // giflib's own open makes the file private (0600): open it as other outputs are (0666 less the umask).
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0)
    throw std::runtime_error("render: " + path.string() + ": cannot open for writing: " + std::strerror(errno));
  GifFileType* gif = EGifOpenFileHandle(fd, &error);
  if (!gif) {
    ::close(fd);
    gif_fail(path, "cannot open for writing", error);
  }
  auto colours = palette();
  ColorMapObject* map = GifMakeMapObject(256, colours.data());
  EGifSetGifVersion(gif, true);
  bool ok = EGifPutScreenDesc(gif, w, h, 8, 0, map) == GIF_OK;
  // Loop for ever (the NETSCAPE2.0 application extension).
  const unsigned char loop[3] = {1, 0, 0};
  ok = ok && EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_OK &&
       EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") == GIF_OK && EGifPutExtensionBlock(gif, 3, loop) == GIF_OK &&
       EGifPutExtensionTrailer(gif) == GIF_OK;
  std::vector<GifByteType> row(static_cast<std::size_t>(w));
  for (std::size_t i = 0; ok && i < frames.size(); ++i) {
    GraphicsControlBlock gcb{DISPOSAL_UNSPECIFIED, false, delay_cs, NO_TRANSPARENT_COLOR};
    GifByteType ext[4];
    EGifGCBToExtension(&gcb, ext);
    ok = EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, ext) == GIF_OK &&
         EGifPutImageDesc(gif, 0, 0, w, h, false, nullptr) == GIF_OK;
    for (int y = 0; ok && y < h; ++y) {
      for (int x = 0; x < w; ++x) row[static_cast<std::size_t>(x)] = index_of(frames[i].at(x, y));
      ok = EGifPutLine(gif, row.data(), w) == GIF_OK;
    }
  }
  const int write_error = gif->Error;
  GifFreeMapObject(map);
  if (EGifCloseFile(gif, &error) != GIF_OK && ok) gif_fail(path, "cannot finish the file", error);
  if (!ok) gif_fail(path, "write error", write_error);
}

int gif_frame_count(const std::filesystem::path& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  if (!gif) gif_fail(path, "cannot open for reading", error);
  const bool ok = DGifSlurp(gif) == GIF_OK;
  const int n = gif->ImageCount;
  const int read_error = gif->Error;
  DGifCloseFile(gif, &error);
  if (!ok) gif_fail(path, "not a readable GIF", read_error);
  return n;
}

}  // namespace render
