#pragma once

#include <string>

namespace exsim {

/// The shortest decimal text that reads back as exactly 'v' ("0.05", "1e-07", "nan").
std::string formatNumber(double v);

/// 'v' with 'digits' digits after the point, the text printf("%.*f", digits, v) writes in
/// the C locale (std::to_chars, which the standard ties to printf, without its cost: the
/// CSVs of a long run hold millions of numbers). 0 <= digits <= 17.
std::string formatFixed(double v, int digits);

}  // namespace exsim
