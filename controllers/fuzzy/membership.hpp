#pragma once
/// Membership functions: a small value type evaluated with a switch (no virtual call, no
/// allocation). Shapes and parameters follow fuzzylite's terms, so an exported system
/// evaluates identically there.
#include <array>
#include <cmath>
#include <string_view>

#include "sim/enum_names.hpp"

namespace gnplab {

enum class MembershipShape {
  Triangle,       ///< (a, b, c): 0 at a, 1 at b, 0 at c
  Trapezoid,      ///< (a, b, c, d): 0 at a, 1 from b to c, 0 at d
  LeftShoulder,   ///< (a, b): 1 up to a, falling to 0 at b
  RightShoulder,  ///< (a, b): 0 up to a, rising to 1 at b
  Gaussian,       ///< (mean, sigma)
};

inline constexpr std::array<EnumName<MembershipShape>, 5> kMembershipShapeNames{{{MembershipShape::Triangle, "triangle"},
                                                                                 {MembershipShape::Trapezoid, "trapezoid"},
                                                                                 {MembershipShape::LeftShoulder, "left_shoulder"},
                                                                                 {MembershipShape::RightShoulder, "right_shoulder"},
                                                                                 {MembershipShape::Gaussian, "gaussian"}}};
/// The YAML/FLL-facing name of a shape ("triangle", "left_shoulder", ...).
constexpr std::string_view shapeName(MembershipShape shape) { return enumName(kMembershipShapeNames, shape); }
/// Number of parameters a shape takes.
constexpr int shapeArity(MembershipShape shape) {
  switch (shape) {
    case MembershipShape::Triangle: return 3;
    case MembershipShape::Trapezoid: return 4;
    default: return 2;
  }
}

struct Membership {
  MembershipShape shape = MembershipShape::Triangle;
  std::array<double, 4> p{};  ///< parameters in the order of the shape's description

  static constexpr Membership triangle(double a, double b, double c) { return {MembershipShape::Triangle, {a, b, c, 0}}; }
  static constexpr Membership trapezoid(double a, double b, double c, double d) {
    return {MembershipShape::Trapezoid, {a, b, c, d}};
  }
  static constexpr Membership leftShoulder(double a, double b) { return {MembershipShape::LeftShoulder, {a, b, 0, 0}}; }
  static constexpr Membership rightShoulder(double a, double b) { return {MembershipShape::RightShoulder, {a, b, 0, 0}}; }
  static constexpr Membership gaussian(double mean, double sigma) { return {MembershipShape::Gaussian, {mean, sigma, 0, 0}}; }

  /// Degree of membership of x, in [0, 1].
  double degree(double x) const noexcept {
    const double a = p[0], b = p[1];
    switch (shape) {
      case MembershipShape::Triangle: {
        const double c = p[2];
        if (x < a || x > c) return 0.0;
        if (x == b) return 1.0;
        return x < b ? (x - a) / (b - a) : (c - x) / (c - b);
      }
      case MembershipShape::Trapezoid: {
        const double c = p[2], d = p[3];
        if (x < a || x > d) return 0.0;
        if (x < b) return (x - a) / (b - a);
        if (x <= c) return 1.0;
        return (d - x) / (d - c);
      }
      case MembershipShape::LeftShoulder:
        if (x <= a) return 1.0;
        if (x >= b) return 0.0;
        return (b - x) / (b - a);
      case MembershipShape::RightShoulder:
        if (x <= a) return 0.0;
        if (x >= b) return 1.0;
        return (x - a) / (b - a);
      case MembershipShape::Gaussian: {
        const double z = (x - a) / b;
        return std::exp(-0.5 * z * z);
      }
    }
    return 0.0;
  }

  /// Empty when the parameters are valid for the shape, else what is wrong.
  std::string_view problem() const;
};

}  // namespace gnplab
