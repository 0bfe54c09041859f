// Every file a run writes, as (name, text) in the order they are written: the tidy tables and
// run.json. The command line stages them into its output folder; the Python module parses the
// same text, so its tables hold the CLI's values by construction.
#pragma once

#include <string>
#include <vector>

#include "result_tables.hpp"

namespace ewhflex {

struct RunFile {
    std::string name;
    std::string text;
};

std::vector<RunFile> run_files(const Scenario& s, const Inputs& in, const ModelRun& r,
                               const RunInfo& info);

}  // namespace ewhflex
