// libFuzzer harness (c): the fuzzed bytes become areas.csv in a copy of the data tables and
// load_inputs reads the whole set, first with no area selected, then (when that is accepted)
// with every area of the table selected, so that the cross-table checks (zones with ambient
// data, ...) see every row. InputError is the expected outcome; anything else is a finding.
#include <cmath>
#include <cstdint>

#include "data_table.hpp"
#include "fuzz_common.hpp"
#include "input_error.hpp"
#include "inputs.hpp"
#include "run_table.hpp"
#include "scenario.hpp"

using ewhflex::InputError;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const fuzz::fs::path& dir = fuzz::data_copy();
    const fuzz::fs::path areas = dir / "areas.csv";
    fuzz::write_file(areas, data, size);

    ewhflex::Scenario s;
    s.file = fuzz::scratch_dir() / "scenario.toml";  // named in messages only
    s.data().classes_csv = dir / "ewh_classes.csv";
    s.data().areas_csv = areas;
    s.data().ambient_csv = dir / "ambient_zone_month_hour.csv";
    s.data().cold_water_csv = dir / "cold_water_monthly.csv";
    s.data().hot_water_share_csv = dir / "hot_water/en12831_3_zero_01_05.csv";
    s.run().months = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    const std::vector<std::string> files{s.file.string(), areas.string(),
                                         s.data().ambient_csv.string()};

    s.run().areas.clear();
    ewhflex::Inputs in;
    try {
        in = ewhflex::load_inputs(s);
    } catch (const InputError& e) {
        fuzz::check_message(e, files);
        return 0;
    }
    if (in.zones.empty() || in.areas.empty()) fuzz::fail("no zones or no areas accepted");
    for (const ewhflex::Area& a : in.areas) {
        if (a.name.empty()) fuzz::fail("an area without a name");
        if (a.zone_percent.size() != in.zones.size()) fuzz::fail("zone shares and zones differ");
        if (!std::isfinite(a.installed_mw) || a.installed_mw < 0.0) fuzz::fail("installed_mw");
        double sum = 0.0;
        for (double z : a.zone_percent) {
            if (!(z >= 0.0 && z <= 100.0)) fuzz::fail("zone share out of range");
            sum += z;
        }
        if (!(sum > 0.0 && sum <= 100.5)) fuzz::fail("zone shares sum out of range");
        s.run().areas.push_back(a.name);
    }
    try {
        const ewhflex::Inputs all = ewhflex::load_inputs(s);
        for (const std::string& name : s.run().areas) (void)all.area(name);
    } catch (const InputError& e) {
        fuzz::check_message(e, files);
    }
    return 0;
}
