#pragma once
/// Trace images in the style of the thesis's figures: the pitch to scale with its four
/// labelled walls and a grid, the robot's trail as white dots and the ball's as red dots,
/// the final robot pose and ball, start markers, a caption, and a legend for several trails.
#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "render/canvas.hpp"
#include "render/color.hpp"
#include "render/image.hpp"
#include "render/offscreen_context.hpp"
#include "render/picture_config.hpp"
#include "sim/field.hpp"
#include "sim/trace.hpp"

namespace gnplab {

/// One trail in an image.
struct TraceLayer {
  const Trace* trace = nullptr;
  std::string label;  ///< legend text (images with several layers)
};

/// Where things land in a trace image. Pixel coordinates: origin top-left, y down.
class TraceImageLayout {
 public:
  TraceImageLayout(const Field& field, const TraceImageConfig& options, int layerCount);

  int width() const { return m_width; }
  int height() const { return m_height; }
  /// The pixel of a pitch point given in cm.
  Eigen::Vector2d toPixel(const Eigen::Vector2d& cm) const {
    return {m_left + cm.x() * m_scale, m_top + (m_field.heightCm - cm.y()) * m_scale};
  }
  double scale() const { return m_scale; }
  double wallThicknessPx() const { return m_wall; }
  /// Top edge of the caption and legend block.
  double footerTop() const { return m_footerTop; }
  /// The caption as lines that fit the image, broken between its " | " parts.
  std::vector<std::string> captionLines(const std::string& caption) const;

 private:
  Field m_field;
  double m_scale, m_wall, m_left, m_top, m_footerTop;
  int m_width, m_height;
};


/// The colours of layer i of n: one layer is the thesis's white robot and red ball.
Rgba robotTrailColor(int layer, int layerCount);
Rgba ballTrailColor(int layer, int layerCount);

/// The traces on the pitch, as a drawing (each trail a group named "robot: LABEL" or "ball: LABEL").
Drawing drawTraceImage(const Field& field, std::span<const TraceLayer> layers, const TraceImageConfig& options);
/// The same drawn by OSMesa. Throws RenderError.
Image renderTraceImage(OffscreenContext& context, const Field& field, std::span<const TraceLayer> layers,
                       const TraceImageConfig& options);

}  // namespace gnplab
