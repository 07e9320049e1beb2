#pragma once
/// An OSMesa off-screen OpenGL context: rendering without a display or a GPU.
///
/// Thread safety: a context is drawn on by one Canvas at a time (a Canvas holds the
/// context's lock for its lifetime). Threads that render in parallel each own a context.
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "render/image.hpp"

namespace gnplab {

class OffscreenContext {
 public:
  /// Largest image side OSMesa renders (OSMESA_MAX_WIDTH/HEIGHT of Mesa's gallium OSMesa).
  static constexpr int kMaxSide = 16384;

  /// Creates the context; throws RenderError naming what is missing if OSMesa cannot.
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// The GL renderer's name, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const char* rendererName();

 private:
  friend class Canvas;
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
