// libFuzzer harness (b): load_scenario on a file holding the fuzzed bytes, in a folder with a
// copy of the data tables (so that data paths such as "data/areas.csv" resolve); when the
// scenario is accepted, its invariants are checked and load_inputs runs on it too.
// InputError is the expected outcome for bad bytes; anything else is a finding.
#include <cstdint>

#include "data_table.hpp"
#include "demand_table.hpp"
#include "flexibility_table.hpp"
#include "fuzz_common.hpp"
#include "input_error.hpp"
#include "inputs.hpp"
#include "room_table.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "thermal_table.hpp"

using ewhflex::InputError;

namespace {

bool small_regular_file(const fuzz::fs::path& p) {
    std::error_code ec;
    return fuzz::fs::is_regular_file(p, ec) && fuzz::fs::file_size(p, ec) < (8u << 20) && !ec;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)fuzz::data_copy();
    static const fuzz::fs::path file = fuzz::scratch_dir() / "scenario.toml";
    fuzz::write_file(file, data, size);
    ewhflex::Scenario s;
    try {
        s = ewhflex::load_scenario(file);
    } catch (const InputError& e) {
        fuzz::check_message(e, {file.string()});
        return 0;
    }
    // What load_scenario accepted, validate_scenario must accept too.
    try {
        ewhflex::validate_scenario(s);
    } catch (const InputError&) {
        fuzz::fail("validate_scenario rejects what load_scenario accepted");
    }
    if (s.run().months.empty() || s.run().areas.empty() || s.flexibility().windows_min.empty())
        fuzz::fail("empty list");
    for (int m : s.run().months)
        if (m < 1 || m > 12) fuzz::fail("month out of range");
    if (s.run().heaters < 1 || s.run().t0min_profiles < 100) fuzz::fail("heaters/t0min_profiles");
    if (!(s.thermal().deadband_c > 0.0) ||
        !(s.thermal().base_setpoint_c <= s.thermal().max_temp_c - s.thermal().half_band_c()) ||
        !(s.thermal().desired_temp_c < s.thermal().base_setpoint_c - s.thermal().half_band_c()))
        fuzz::fail("thermal set-points out of order");
    if (s.demand().draw_min_duration_min > s.demand().draw_max_duration_min ||
        s.demand().draw_min_flow_lpm > s.demand().draw_max_flow_lpm ||
        s.room().room_min_c.lo > s.room().room_min_c.hi ||
        s.room().room_max_c.lo > s.room().room_max_c.hi ||
        s.room().room_min_c.hi > s.room().room_max_c.lo)
        fuzz::fail("a range with low above high");

    const std::vector<fuzz::fs::path> paths{s.data().classes_csv, s.data().areas_csv,
                                            s.data().ambient_csv, s.data().cold_water_csv,
                                            s.data().hot_water_share_csv};
    std::vector<std::string> files{file.string()};
    for (const auto& p : paths) {
        if (!small_regular_file(p)) return 0;  // e.g. a path into /proc: not worth reading
        files.push_back(p.string());
    }
    try {
        (void)ewhflex::load_inputs(s);
    } catch (const InputError& e) {
        fuzz::check_message(e, files);
    }
    return 0;
}
