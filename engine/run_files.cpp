#include "run_files.hpp"

namespace ewhflex {

std::vector<RunFile> run_files(const Scenario& s, const Inputs& in, const ModelRun& r,
                               const RunInfo& info) {
    return {{"profiles.csv", profiles_csv(s, r)},
            {"flexibility.csv", flexibility_csv(s, r)},
            {"subaggregates.csv", subaggregates_csv(s, in, r)},
            {"energy.csv", energy_csv(s, in, r)},
            {"run.json", run_json(s, in, r, info)}};
}

}  // namespace ewhflex
