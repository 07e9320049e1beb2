#pragma once
/// Drawings as SVG 1.1 text: vector figures for papers, with the same shapes as the PNG that
/// rasterise draws (render/canvas.hpp). Text stays text, in DejaVu Sans; named groups (a plot's
/// series, a trace's trail) become <g data-group="NAME">.
#include <string>

#include "render/canvas.hpp"

namespace gnplab {

std::string toSvg(const Drawing& drawing);

/// Text as XML (and HTML) character data or an attribute value: & < > " escaped, appended to `out`.
void appendXmlEscaped(std::string& out, std::string_view text);

}  // namespace gnplab
