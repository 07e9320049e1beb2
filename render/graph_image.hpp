#pragma once
/// Graphs drawn headless: Graphviz's library (libgvc, in-process) lays out a DOT text with
/// `dot` and renders it as PNG — the picture of an evolved GNP network (Figure 5.6's kind).
#include <cstdint>
#include <string_view>
#include <vector>

namespace gnplab {

/// The most edges a graph picture is drawn with [ours]. Graphviz's dot layout grows fast with the
/// edges and cannot be stopped once started: measured on a GNP individual, 130 connections lay
/// out in 0.1 s, 370 in 3 s, and a judgment of 1000 thresholds ran for more than 10 minutes.
/// A larger graph is not drawn (its DOT file still is), and `gnplab validate` warns of it.
inline constexpr int kMaxDrawnEdges = 256;

/// The PNG bytes of a DOT graph; throws RenderError when Graphviz cannot read or draw it.
/// Graphviz's messages are kept out of the terminal and put into the error, if there is one.
std::vector<std::uint8_t> renderDotPng(std::string_view dot);

}  // namespace gnplab
