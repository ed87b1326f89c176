// The one number formatter of files: every CSV, JSON-adjacent text and option value wsd writes.
#pragma once

#include <string>

namespace wsd {

// The shortest decimal that reads back to the same double (std::to_chars): "0.1", "1e-07",
// "3.14159265358979"; "inf", "-inf", "nan" for the non-finite values.
std::string FormatNumber(double value);

}  // namespace wsd
