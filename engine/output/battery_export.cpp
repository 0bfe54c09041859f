#include "battery_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "csv_write.hpp"
#include "input_error.hpp"

namespace ewhflex {

using kernels::HOURS_PER_DAY;

namespace {

constexpr std::array<int, 12> DAYS_IN_MONTH{31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
constexpr std::array<const char*, 12> MONTH_NAMES{"January",   "February", "March",    "April",
                                                  "May",       "June",     "July",     "August",
                                                  "September", "October",  "November", "December"};

// The twelve batteries of `area`, by month; throws naming the months it lacks.
std::array<const Battery*, 12> months_of(const std::vector<AreaMonthBattery>& batteries,
                                         const std::string& area, const std::string& source) {
    std::array<const Battery*, 12> months{};
    for (const AreaMonthBattery& b : batteries)
        if (b.area == area) months[std::size_t(b.month - 1)] = &b.battery;
    std::vector<std::string> missing;
    for (std::size_t m = 0; m < months.size(); ++m)
        if (!months[m]) missing.push_back(fmt::format("{} ({})", m + 1, MONTH_NAMES[m]));
    if (!missing.empty())
        throw InputError(source, 0, 0,
                         fmt::format("area {} has no battery for months {}; expected all 12 "
                                     "months of the year (run the scenario with months = [1, 2, "
                                     "..., 12], e.g. --months 1,2,3,4,5,6,7,8,9,10,11,12)",
                                     quote_value(area), fmt::join(missing, ", ")));
    return months;
}

}  // namespace

bool leap_year(int year) {
    return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

std::string vbat_year_csv(const std::vector<AreaMonthBattery>& batteries, int year,
                          const std::string& source) {
    std::vector<std::string> areas;
    for (const AreaMonthBattery& b : batteries)
        if (std::find(areas.begin(), areas.end(), b.area) == areas.end()) areas.push_back(b.area);
    std::string out =
        "area,hour_of_year,timestamp,upper_power,lower_power,upper_energy,lower_energy,"
        "base_power,alpha_per_h\n";
    for (const std::string& area : areas) {
        const std::array<const Battery*, 12> months = months_of(batteries, area, source);
        const std::string cell = csv_cell(area);
        int hour_of_year = 0;
        for (int m = 1; m <= 12; ++m) {
            const Battery& b = *months[std::size_t(m - 1)];
            // 29 February is never written: DAYS_IN_MONTH has 28 for February.
            for (int day = 1; day <= DAYS_IN_MONTH[std::size_t(m - 1)]; ++day)
                for (int h = 0; h < HOURS_PER_DAY; ++h) {
                    const BatteryHour& x = b.hours[std::size_t(h)];
                    out += fmt::format(
                        "{},{},{:04d}-{:02d}-{:02d}T{:02d}:00,{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},"
                        "{:.9f}\n",
                        cell, ++hour_of_year, year, m, day, h, x.u_up_mw, x.u_down_mw, x.e_up_mwh,
                        x.e_down_mwh, x.p_base_mw, b.alpha_per_h);
                }
        }
    }
    return out;
}

}  // namespace ewhflex
