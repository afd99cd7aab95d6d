#pragma once
// Number formatting shared by the reports, summaries and pictures' captions.

#include <string>

namespace baseplan {

/// `v` in fixed-point notation with `digits` decimals ("%.*f"): fixed(0.12345, 3) == "0.123".
std::string fixed(double v, int digits);

}  // namespace baseplan
