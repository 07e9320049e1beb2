#pragma once
/// Graphs drawn headless: Graphviz's library (libgvc, in-process) lays out a DOT text with
/// `dot` and renders it as PNG — the picture of an evolved GNP network (Figure 5.6's kind).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "render/picture_config.hpp"

namespace gnplab {

/// The PNG bytes of a DOT graph; throws RenderError when Graphviz cannot read or draw it.
/// Graphviz's messages are kept out of the terminal and put into the error, if there is one.
std::vector<std::uint8_t> renderDotPng(std::string_view dot);
/// The same graph as SVG text (its nodes' <title>s are their DOT names).
std::string renderDotSvg(std::string_view dot);
/// The number of edges of a DOT text (its "->"): a graph of more than kMaxDrawnEdges is not drawn.
int dotEdgeCount(std::string_view dot);

}  // namespace gnplab
