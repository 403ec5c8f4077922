#pragma once

#include <string>
#include <vector>

#include "experiment/experiment_reading.h"
#include "experiment/findings.h"
#include "experiment/paired_tests.h"

namespace exsim {

// The markdown report of a finished experiment (exsim report): how the runs ended, summary
// tables, reachable coverage and competitive ratios, the figures and every claim tested, per
// variant, with the finding x variant table when the experiment has variants.

/// The report; figure paths are relative to results.dir (a variant's under figures/<name>/).
std::string reportMarkdown(const ExperimentResults& results,
                           const std::vector<std::string>& figure_files,
                           const VerdictRule& rule = {});

/// Writes results.dir/report.md atomically; returns its path.
std::string writeReport(const ExperimentResults& results,
                        const std::vector<std::string>& figure_files, const VerdictRule& rule = {});

}  // namespace exsim
