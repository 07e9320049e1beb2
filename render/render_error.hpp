#pragma once
#include <stdexcept>

namespace gnplab {

/// Rendering could not be done (no off-screen context, image too large, a PNG error).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gnplab
