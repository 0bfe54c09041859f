// libFuzzer harness (b): load_scenario on a file holding the fuzzed bytes, in a folder with a
// copy of the data tables (so that data paths such as "data/areas.csv" resolve); when the
// scenario is accepted, its invariants are checked and load_inputs runs on it too.
// InputError is the expected outcome for bad bytes; anything else is a finding.
#include <cstdint>

#include "fuzz_common.hpp"
#include "input_error.hpp"
#include "inputs.hpp"
#include "scenario.hpp"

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
    if (s.months.empty() || s.areas.empty() || s.windows_min.empty()) fuzz::fail("empty list");
    for (int m : s.months)
        if (m < 1 || m > 12) fuzz::fail("month out of range");
    if (s.heaters < 1 || s.t0min_profiles < 100) fuzz::fail("heaters/t0min_profiles");
    if (!(s.deadband_c > 0.0) || !(s.base_setpoint_c <= s.max_temp_c - s.half_band_c()) ||
        !(s.desired_temp_c < s.base_setpoint_c - s.half_band_c()))
        fuzz::fail("thermal set-points out of order");
    if (s.draw_min_duration_min > s.draw_max_duration_min ||
        s.draw_min_flow_lpm > s.draw_max_flow_lpm || s.room_min_c.lo > s.room_min_c.hi ||
        s.room_max_c.lo > s.room_max_c.hi || s.room_min_c.hi > s.room_max_c.lo)
        fuzz::fail("a range with low above high");

    const std::vector<fuzz::fs::path> paths{s.classes_csv, s.areas_csv, s.ambient_csv,
                                            s.cold_water_csv, s.hot_water_share_csv};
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
