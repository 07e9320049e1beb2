#include "controllers/fuzzy/membership.hpp"

namespace gnplab {

std::string_view Membership::problem() const {
  for (int i = 0; i < shapeArity(shape); ++i) {
    if (!std::isfinite(p[static_cast<std::size_t>(i)])) return "parameters must be finite numbers";
  }
  switch (shape) {
    case MembershipShape::Triangle:
      if (!(p[0] <= p[1] && p[1] <= p[2] && p[0] < p[2])) return "a triangle needs a <= b <= c with a < c";
      break;
    case MembershipShape::Trapezoid:
      if (!(p[0] <= p[1] && p[1] <= p[2] && p[2] <= p[3] && p[0] < p[3])) {
        return "a trapezoid needs a <= b <= c <= d with a < d";
      }
      break;
    case MembershipShape::LeftShoulder:
    case MembershipShape::RightShoulder:
      if (!(p[0] < p[1])) return "a shoulder needs a < b";
      break;
    case MembershipShape::Gaussian:
      if (!(p[1] > 0)) return "a gaussian needs sigma > 0";
      break;
  }
  return {};
}

}  // namespace gnplab
