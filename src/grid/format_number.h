#pragma once

#include <string>

namespace exsim {

/// The shortest decimal text that reads back as exactly 'v' ("0.05", "1e-07", "nan").
std::string formatNumber(double v);

}  // namespace exsim
