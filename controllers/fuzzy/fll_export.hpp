#pragma once
/// Export to fuzzylite's FLL format: a singleton-output system is a Takagi–Sugeno engine
/// with Constant output terms and the WeightedAverage defuzzifier, the same centre of mass.
#include <string>

#include "controllers/fuzzy/fuzzy_system.hpp"

namespace gnplab {

/// The system as FLL text. Names are made FLL identifiers (characters other than letters,
/// digits and '_' become '_'); numbers are written so that they read back exactly.
std::string toFll(const FuzzySystem& system);

/// A name as an FLL identifier.
std::string fllIdentifier(std::string_view name);

}  // namespace gnplab
