#pragma once
/// The gnplab version (CMake's project version), recorded in every output folder.
#include <string_view>

namespace gnplab {

inline constexpr std::string_view kGnplabVersion = GNPLAB_VERSION;

}  // namespace gnplab
