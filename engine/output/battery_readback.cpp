#include "battery_readback.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <map>

#include "csv_table.hpp"
#include "input_error.hpp"
#include "output_dir.hpp"

namespace ewhflex {

using kernels::HOURS_PER_DAY;

namespace {

constexpr const char* BATTERY_FILE = "battery.csv";

}  // namespace

std::vector<AreaMonthBattery> assemble_batteries(const std::vector<BatteryRow>& rows,
                                                 const BatteryRowFailure& fail) {
    // (area's order, month) -> the battery and, per hour, the row that gave it (or none).
    struct Assembled {
        Battery battery;
        std::size_t first_row = 0;
        std::array<std::size_t, HOURS_PER_DAY> row_of_hour{};
        int hours = 0;
    };
    constexpr std::size_t NONE = std::numeric_limits<std::size_t>::max();
    std::vector<std::string> areas;
    std::map<std::pair<std::size_t, int>, Assembled> found;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const BatteryRow& r = rows[i];
        auto area = std::find(areas.begin(), areas.end(), r.area);
        if (area == areas.end()) area = areas.insert(area, r.area);
        const auto [it, fresh] =
            found.try_emplace({std::size_t(area - areas.begin()), r.month}, Assembled{});
        Assembled& a = it->second;
        if (fresh) {
            a.first_row = i;
            a.row_of_hour.fill(NONE);
            a.battery.alpha_per_h = r.alpha_per_h;
        }
        const std::size_t hour = std::size_t(r.hour);
        if (a.row_of_hour[hour] != NONE)
            fail(i, fmt::format("area {} month {} hour {} appears twice; expected each hour "
                                "of an area-month once",
                                quote_value(r.area), r.month, r.hour));
        if (r.alpha_per_h != a.battery.alpha_per_h)
            fail(i, fmt::format("alpha_per_h {} differs from {} of the area-month's first row; "
                                "expected one leakage per area and month",
                                r.alpha_per_h, a.battery.alpha_per_h));
        a.row_of_hour[hour] = i;
        a.battery.hours[hour] = r.values;
        ++a.hours;
    }
    std::vector<AreaMonthBattery> out;
    for (const auto& [key, a] : found) {
        if (a.hours != HOURS_PER_DAY) {
            std::vector<int> missing;
            for (int h = 0; h < HOURS_PER_DAY; ++h)
                if (a.row_of_hour[std::size_t(h)] == NONE) missing.push_back(h);
            fail(a.first_row,
                 fmt::format("area {} month {} has no rows for hours {}; expected hours 0 to 23",
                             quote_value(areas[key.first]), key.second, fmt::join(missing, ", ")));
        }
        out.push_back({areas[key.first], key.second, a.battery});
    }
    return out;
}

std::vector<AreaMonthBattery> read_run_batteries(const std::filesystem::path& run_dir,
                                                 BatteryModel model) {
    const CsvTable t =
        CsvTable::parse(read_committed_file(run_dir, BATTERY_FILE), run_dir / BATTERY_FILE);
    const auto column = [&t](std::string_view name) {
        const auto& h = t.header();
        const auto it = std::find(h.begin(), h.end(), name);
        if (it == h.end())
            t.fail_header("has no column " + quote_value(name) +
                          "; expected the columns of battery.csv (docs/model.md §22)");
        return std::size_t(it - h.begin());
    };
    // A limit's column: "u_up" + "_mw", or "u_up_refined" + "_mw" for the refined battery.
    const auto limit = [&](std::string_view stem, std::string_view unit) {
        return column(std::string(stem) + (model == BatteryModel::refined ? "_refined" : "") +
                      std::string(unit));
    };
    const std::size_t area = column("area"), month = column("month"), hour = column("hour"),
                      p_base = column("p_base_mw"), u_up = limit("u_up", "_mw"),
                      u_down = limit("u_down", "_mw"), e_up = limit("e_up", "_mwh"),
                      e_down = limit("e_down", "_mwh"), alpha = column("alpha_per_h");
    constexpr double BIG = std::numeric_limits<double>::max();
    std::vector<BatteryRow> rows;
    for (const CsvRow& row : t.rows()) {
        rows.push_back({t.text(row, area),
                        t.integer_in(row, month, 1, 12),
                        t.integer_in(row, hour, 0, HOURS_PER_DAY - 1),
                        {t.number_in(row, p_base, 0.0, BIG), t.number_in(row, u_up, 0.0, BIG),
                         t.number_in(row, u_down, 0.0, BIG), t.number_in(row, e_up, 0.0, BIG),
                         t.number_in(row, e_down, 0.0, BIG)},
                        t.number_in(row, alpha, 0.0, BIG)});
    }
    return assemble_batteries(rows, [&t](std::size_t i, const std::string& message) {
        throw InputError(t.path(), t.rows()[i].line, 0, message);
    });
}

}  // namespace ewhflex
