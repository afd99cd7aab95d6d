#pragma once
// Number formatting shared by the reports, summaries and pictures' captions.

#include <string>

namespace baseplan {

/// `v` in fixed-point notation with `digits` decimals ("%.*f"): fixed(0.12345, 3) == "0.123".
std::string fixed(double v, int digits);

/// `v` to `digits` significant digits, as a message shows it ("%.*g", the stream default of 6):
/// significant(0.1) == "0.1", significant(1e-9) == "1e-09", significant(0.123456789, 4) ==
/// "0.1235"; 15 digits show a typed decimal as typed.
std::string significant(double v, int digits = 6);

}  // namespace baseplan
