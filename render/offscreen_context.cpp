#include "render/offscreen_context.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <cstdio>
#include <string>

#include "render/render_error.hpp"

namespace gnplab {

struct OffscreenContext::Native {
  OSMesaContext context = nullptr;
};

OffscreenContext::OffscreenContext() : m_native(std::make_unique<Native>()) {
  m_native->context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (m_native->context == nullptr) {
    throw RenderError(
        "cannot create an OSMesa off-screen OpenGL context (OSMesaCreateContextExt failed): is Mesa's OSMesa "
        "with a software driver installed? (Debian: apt-get install libosmesa6)");
  }
}

OffscreenContext::~OffscreenContext() {
  if (m_native->context != nullptr) OSMesaDestroyContext(m_native->context);
}

void OffscreenContext::bind(int width, int height) {
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    throw RenderError("an image of " + std::to_string(width) + " x " + std::to_string(height) +
                      " px is beyond the off-screen renderer's limit of 1 to " + std::to_string(kMaxSide) +
                      " px per side: lower the pixels per centimetre or the image size");
  }
  m_width = width;
  m_height = height;
  m_buffer.assign(4ull * width * height, 0);
  if (!OSMesaMakeCurrent(m_native->context, m_buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    throw RenderError("OSMesaMakeCurrent failed for a " + std::to_string(width) + " x " + std::to_string(height) +
                      " px buffer");
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the image
  glViewport(0, 0, width, height);
}

Image OffscreenContext::read() {
  glFinish();
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    throw RenderError("OpenGL error " + std::to_string(error) + " while rendering");
  }
  Image image;
  image.width = m_width;
  image.height = m_height;
  image.rgba = m_buffer;
  return image;
}

const char* OffscreenContext::rendererName() {
  std::lock_guard lock(m_mutex);
  bind(1, 1);
  return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

std::string imageCost(int width, int height) {
  const double pixels = static_cast<double>(width) * static_cast<double>(height);
  if (pixels <= 50e6) return "";
  char text[160];
  std::snprintf(text, sizeof text, "is %d x %d px: drawing it takes about %.1f GB of memory and %.0f s", width, height, pixels * 12.5e-9,
                pixels * 75e-9);
  return text;
}

}  // namespace gnplab

#if defined(__has_feature)
#if __has_feature(address_sanitizer)  // clang's spelling of GCC's __SANITIZE_ADDRESS__
#define GNPLAB_ADDRESS_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(GNPLAB_ADDRESS_SANITIZER)
// LeakSanitizer reads this at exit, so a sanitizer build of any gnplab program is usable as it
// is, with no LSAN_OPTIONS. (It lives here because this file is linked into every program that
// can create an OSMesa context.) Mesa's OSMesa keeps its framebuffers in a process-wide list
// that OSMesaDestroyContext never frees (Mesa 22.3, even after unbinding); Graphviz 2.42's text
// layout keeps fontconfig's caches and some label memory after gvFreeContext: not gnplab's leaks.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\nleak:libgvc.so\nleak:libcgraph.so\nleak:libfontconfig.so\nleak:libgvplugin\n";
}
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif
