#include "render/graph_image.hpp"

#include <graphviz/gvc.h>

#include <memory>
#include <mutex>
#include <string>

#include "render/render_error.hpp"

namespace gnplab {

namespace {

std::string g_graphvizMessages;  ///< what Graphviz said during the current drawing (under the mutex)

int keepGraphvizMessage(char* message) {
  if (g_graphvizMessages.size() < 2000) g_graphvizMessages += message;
  return 0;
}

/// The one Graphviz context of the process, made at the first drawing and never freed. Graphviz
/// 2.42's pango plugin caches the font of the last text it measured across contexts: a context
/// made after another was freed reads that one's freed memory (AddressSanitizer: heap-use-after-free
/// in textspan_size, seen on the second run into a folder in one process).
GVC_t* graphvizContext() {
  static GVC_t* const context = gvContext();
  return context;
}

/// The graph laid out by dot and rendered in a Graphviz output format.
std::vector<std::uint8_t> renderDot(std::string_view dot, const char* format) {
  // Graphviz keeps global state (its error buffer, the cgraph discipline): one drawing at a time.
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  // Its messages ("graph is too large for cairo-renderer bitmaps") would reach stderr even under
  // --quiet: they are kept, and reported only with a failure.
  g_graphvizMessages.clear();
  agseterrf(&keepGraphvizMessage);
  GVC_t* const gvc = graphvizContext();
  if (gvc == nullptr) throw RenderError("Graphviz: cannot create a context");
  const std::string text(dot);
  const std::unique_ptr<Agraph_t, int (*)(Agraph_t*)> graph(agmemread(text.c_str()), &agclose);
  if (!graph) throw RenderError("Graphviz: cannot read the DOT graph");
  if (gvLayout(gvc, graph.get(), "dot") != 0) throw RenderError("Graphviz: the dot layout failed");
  char* data = nullptr;
  unsigned int length = 0;
  const int rendered = gvRenderData(gvc, graph.get(), format, &data, &length);
  std::vector<std::uint8_t> png;
  if (rendered == 0 && data != nullptr) png.assign(data, data + length);
  gvFreeRenderData(data);
  gvFreeLayout(gvc, graph.get());
  if (png.empty()) {
    throw RenderError("Graphviz: cannot render " + std::string(format) + " (is the cairo plugin installed?)" +
                      (g_graphvizMessages.empty() ? std::string() : ": " + g_graphvizMessages));
  }
  return png;
}

}  // namespace

std::vector<std::uint8_t> renderDotPng(std::string_view dot) { return renderDot(dot, "png"); }

std::string renderDotSvg(std::string_view dot) {
  const std::vector<std::uint8_t> svg = renderDot(dot, "svg");
  return {svg.begin(), svg.end()};
}

int dotEdgeCount(std::string_view dot) {
  int n = 0;
  for (std::size_t at = dot.find("->"); at != std::string_view::npos; at = dot.find("->", at + 2)) ++n;
  return n;
}

}  // namespace gnplab
