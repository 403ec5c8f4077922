#pragma once

#include <string>
#include <vector>

namespace exsim {

// Small text helpers shared by the report, the findings and the paired tests.

/// printf into a std::string (at most 511 characters).
std::string formatText(const char* format, ...) __attribute__((format(printf, 1, 2)));

/// The items joined with 'separator'.
std::string joinText(const std::vector<std::string>& items, const char* separator = ", ");

/// The file stem of a map path ("maps/a/b.yaml" -> "b"); a bundled name stays itself.
std::string mapStemOf(const std::string& map);

/// Mean and median of a sample; 0 for an empty one.
double sampleMean(const std::vector<double>& values);
double sampleMedian(std::vector<double> values);

}  // namespace exsim
