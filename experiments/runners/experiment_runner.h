#pragma once

#include <string>
#include <vector>

namespace placegrasp {

/// Runs the experiment a config names by its `experiment:` key (paper_tables, solver_comparison,
/// sensing) and returns the names of the files it wrote to out_dir, all together or not at all.
/// `progress` draws a progress bar on stderr when it is a terminal.
/// @throws std::invalid_argument "FILE:LINE: KEY: what is wrong" for a bad config.
std::vector<std::string> RunExperiment(const std::string& config, const std::string& out_dir,
                                       const std::string& commit, bool progress);

}  // namespace placegrasp
