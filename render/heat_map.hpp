#pragma once
/// Heat maps: a grid of cells, one value each, shaded on a logarithmic scale with the value
/// written in the cell; zero cells are marked. A learned table's state coverage is one (the 105
/// states of chapter 4: rows wall distance × wall angle, columns ball angle).
#include <string>
#include <vector>

#include "render/canvas.hpp"
#include "render/image.hpp"
#include "render/offscreen_context.hpp"

namespace gnplab {

struct HeatMap {
  std::string title;
  std::vector<std::string> rowLabels;
  std::vector<std::string> columnLabels;
  std::vector<double> values;  ///< row-major, rows × columns, each ≥ 0
  std::vector<std::string> caption;  ///< lines under the grid
};

/// The map's drawing; throws std::invalid_argument when values do not fill the grid.
Drawing drawHeatMap(const HeatMap& map);
/// Drawn by OSMesa. Throws RenderError (and std::invalid_argument as drawHeatMap).
Image renderHeatMap(OffscreenContext& context, const HeatMap& map);

}  // namespace gnplab
