#pragma once
/// An OSMesa off-screen OpenGL context: rendering without a display or a GPU.
///
/// Thread safety: a context rasterises one drawing at a time (rasterise holds the context's
/// lock). Threads that render in parallel each own a context.
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "render/image.hpp"
#include "render/picture_config.hpp"

namespace gnplab {

struct Drawing;

/// "is W x H px: drawing it takes about G GB of memory and S s" for an image large enough that
/// its cost deserves a warning (more than 50 million pixels; measured: about 12.5 bytes and 75 ns
/// a pixel, 16384 x 13400 px 2.7 GB and 16 s), else "".
std::string imageCost(int width, int height);

class OffscreenContext {
 public:
  /// Largest image side OSMesa renders.
  static constexpr int kMaxSide = kMaxImageSide;

  /// Creates the context; throws RenderError naming what is missing if OSMesa cannot.
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// The GL renderer's name, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const char* rendererName();

 private:
  friend Image rasterise(OffscreenContext& context, const Drawing& drawing);
  struct Native;
  /// Bind a width × height colour buffer to the calling thread; throws RenderError.
  void bind(int width, int height);
  /// The finished frame, top row first; throws RenderError on a GL error.
  Image read();

  std::unique_ptr<Native> m_native;
  std::vector<std::uint8_t> m_buffer;
  int m_width = 0;
  int m_height = 0;
  std::mutex m_mutex;
};

}  // namespace gnplab
