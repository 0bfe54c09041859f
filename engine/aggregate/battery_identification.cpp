#include "battery_identification.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <utility>

#include "condition_kinds.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "water_constants.hpp"

namespace ewhflex {

using kernels::HOURS_PER_DAY;
using kernels::MINUTES_PER_DAY;

namespace {

constexpr double JOULES_PER_MWH = 3.6e9;

// What one simulated heater of a type stands for in an area: the real heaters and their heat
// capacity rho V S_w (J/K each) and shell conductance 1/R (W/K each).
struct TypeWeights {
    double real_heaters = 0.0;
    double capacity_j_k = 0.0;
    double conductance_w_k = 0.0;

    // The MWh one unit of a battery tally's fixed-point heat sums stands for, per sample.
    double mwh_per_unit(double samples) const {
        return real_heaters * capacity_j_k / BATTERY_UNITS_PER_K / samples / JOULES_PER_MWH;
    }
};

TypeWeights type_weights(const WaterConstants& water, const Inputs& in,
                         const SubaggregateType& type, double nominal_mw) {
    const EwhClass& c = in.classes[type.ewh_class];
    return {nominal_mw / (c.power_w * 1e-6),
            water.water_density * c.capacity_l * water.water_specific_heat,
            1.0 / c.shell_resistance_c_per_w};
}

// Leakage in 1/h: 3600 s/h times the real heaters' conductance over their heat capacity.
double leakage_per_h(const WaterConstants& water, const Inputs& in,
                     const std::vector<SubaggregateType>& types, const Eigen::MatrixXd& nominal_mw,
                     std::size_t area) {
    double conductance = 0.0, capacity = 0.0;
    for (std::size_t t = 0; t < types.size(); ++t) {
        const TypeWeights w =
            type_weights(water, in, types[t], nominal_mw(Eigen::Index(area), Eigen::Index(t)));
        conductance += w.real_heaters * w.conductance_w_k;
        capacity += w.real_heaters * w.capacity_j_k;
    }
    return capacity > 0.0 ? 3600.0 * conductance / capacity : 0.0;
}

// The refined battery's horizons: its power is what the heaters hold for an hour, its energy
// what they take (give) in four hours, both from the hour's start.
constexpr int POWER_HOURS = 1;
constexpr int ENERGY_HOURS = 4;

// The type's mean duty over `hours` from the start of `hour` (past midnight the day repeats).
double duty_from(const ConditionTally& base, double samples, int hour, int hours) {
    std::int64_t on = 0;
    for (int m = hour * 60; m < (hour + hours) * 60; ++m) on += base.on[m % MINUTES_PER_DAY];
    return double(on) / (samples * 60.0 * hours);
}

// A ladder's sum of min(margin, x) at x kelvin, linear between its caps (and 0 at 0 K): the sum
// is concave in x, so the line between caps is below it. Beyond the last cap, the last.
double capped_sum(const BatteryLadder& ladder, double x) {
    // The caps are 1, 2, ..., 32 K: x lies between caps j and j + 1 K (cap 0: the sum is 0).
    if (x >= BATTERY_LADDER_STEPS) return double(ladder.back());
    const int j = int(x);
    const double below = j == 0 ? 0.0 : double(ladder[std::size_t(j - 1)]);
    return below + (x - j) * (double(ladder[std::size_t(j)]) - below);
}

// Every hourly figure of a battery, for the intervals.
constexpr std::array<double BatteryHour::*, 5> HOUR_FIGURES{
    &BatteryHour::p_base_mw, &BatteryHour::u_up_mw, &BatteryHour::u_down_mw, &BatteryHour::e_up_mwh,
    &BatteryHour::e_down_mwh};

}  // namespace

Battery identify_battery(const Scenario& s, const Inputs& in,
                         const std::vector<SubaggregateType>& types,
                         const Eigen::MatrixXd& nominal_mw, const HeaterSample& sample,
                         std::size_t area, std::size_t month) {
    // Power a sample's counts stand for, summed over the types in their order (as the
    // profiles are, area_profiles.cpp), and the heat of its fixed-point temperature sums.
    std::vector<double> chargeable_mw(MINUTES_PER_DAY, 0.0), sheddable_mw(MINUTES_PER_DAY, 0.0);
    Battery b;
    for (std::size_t t = 0; t < types.size(); ++t) {
        const double nominal = nominal_mw(Eigen::Index(area), Eigen::Index(t));
        const BatteryTally& tally = sample.tallies.battery(t, month);
        for (int m = 0; m < MINUTES_PER_DAY; ++m) {
            chargeable_mw[std::size_t(m)] += nominal * double(tally.chargeable[m]) / sample.samples;
            sheddable_mw[std::size_t(m)] += nominal * double(tally.sheddable[m]) / sample.samples;
        }
        const double mwh_per_unit =
            type_weights(s.water(), in, types[t], nominal).mwh_per_unit(sample.samples);
        for (int h = 0; h < HOURS_PER_DAY; ++h) {
            b.hours[std::size_t(h)].e_up_mwh += mwh_per_unit * double(tally.room_below_max[h]);
            b.hours[std::size_t(h)].e_down_mwh += mwh_per_unit * double(tally.heat_above_lo[h]);
        }
    }
    const std::span<const double> base = sample.profiles(area, month, BASE);
    for (int h = 0; h < HOURS_PER_DAY; ++h) {
        BatteryHour& hour = b.hours[std::size_t(h)];
        double sum = 0.0;
        hour.u_up_mw = hour.u_down_mw = std::numeric_limits<double>::infinity();
        for (int m = h * 60; m < (h + 1) * 60; ++m) {
            sum += base[std::size_t(m)];
            hour.u_up_mw =
                std::min(hour.u_up_mw, chargeable_mw[std::size_t(m)] - base[std::size_t(m)]);
            hour.u_down_mw =
                std::min(hour.u_down_mw, base[std::size_t(m)] - sheddable_mw[std::size_t(m)]);
        }
        hour.p_base_mw = sum / 60.0;
    }
    b.alpha_per_h = leakage_per_h(s.water(), in, types, nominal_mw, area);
    return b;
}

Battery refine_battery(const Scenario& s, const Inputs& in,
                       const std::vector<SubaggregateType>& types,
                       const Eigen::MatrixXd& nominal_mw, const HeaterSample& sample,
                       std::size_t area, std::size_t month, const Battery& spec) {
    // Per type: a heater on heats at rise K/h; over d hours its losses (draws and shell)
    // take about duty * rise * d, the heat the base gives it. Held up, it adds at most
    // (1 - duty) * rise * d of its own or its room; held down, it saves at most
    // duty * rise * d or its heat above T_lo, whichever is less (docs/model.md §22).
    std::array<double, HOURS_PER_DAY> power_up{}, power_down{}, energy_up{}, energy_down{};
    for (std::size_t t = 0; t < types.size(); ++t) {
        const double nominal = nominal_mw(Eigen::Index(area), Eigen::Index(t));
        const TypeWeights w = type_weights(s.water(), in, types[t], nominal);
        const double rise_k_h = in.classes[types[t].ewh_class].power_w * 3600.0 / w.capacity_j_k;
        const double mwh_per_unit = w.mwh_per_unit(sample.samples);
        const BatteryTally& tally = sample.tallies.battery(t, month);
        const ConditionTally& base = sample.tallies(t, month, BASE);
        for (int h = 0; h < HOURS_PER_DAY; ++h) {
            // What the type holds over `hours` each way, from its mean duty over them.
            const auto held = [&](int hours) {
                const double duty = duty_from(base, sample.samples, h, hours);
                const auto one_way = [&](const BatteryLadder& ladder, double share) {
                    return mwh_per_unit * capped_sum(ladder, rise_k_h * hours * share);
                };
                return std::pair{one_way(tally.room_capped[std::size_t(h)], 1.0 - duty),
                                 one_way(tally.above_capped[std::size_t(h)], duty)};
            };
            const auto [power_in, power_out] = held(POWER_HOURS);
            const auto [energy_in, energy_out] = held(ENERGY_HOURS);
            power_up[std::size_t(h)] += power_in / POWER_HOURS;
            power_down[std::size_t(h)] += power_out / POWER_HOURS;
            energy_up[std::size_t(h)] += energy_in;
            energy_down[std::size_t(h)] += energy_out;
        }
    }
    Battery b = spec;
    for (std::size_t h = 0; h < std::size_t(HOURS_PER_DAY); ++h) {
        BatteryHour& hour = b.hours[h];
        hour.u_up_mw = std::min(hour.u_up_mw, power_up[h]);
        hour.u_down_mw = std::min(hour.u_down_mw, power_down[h]);
        hour.e_up_mwh = energy_up[h];
        hour.e_down_mwh = energy_down[h];
    }
    return b;
}

// The interval of every hourly figure of `value` from the replicas' `parts`, centred on it.
void set_intervals(const Battery& value, const std::vector<Battery>& parts,
                   const Interval& interval, Battery& lo, Battery& hi) {
    std::vector<double> values(parts.size());
    lo = hi = value;
    for (int h = 0; h < HOURS_PER_DAY; ++h)
        for (double BatteryHour::*figure : HOUR_FIGURES) {
            for (std::size_t r = 0; r < parts.size(); ++r)
                values[r] = parts[r].hours[std::size_t(h)].*figure;
            const double half = interval.half_width(values);
            lo.hours[std::size_t(h)].*figure -= half;
            hi.hours[std::size_t(h)].*figure += half;
        }
}

std::vector<AreaBattery> area_batteries(const Scenario& s, const Inputs& in,
                                        const std::vector<SubaggregateType>& types,
                                        const Eigen::MatrixXd& nominal_mw, const HeaterSample& full,
                                        const std::vector<HeaterSample>& replicas,
                                        const Interval& interval) {
    std::vector<AreaBattery> out;
    for (std::size_t a = 0; a < s.run().areas.size(); ++a)
        for (std::size_t mi = 0; mi < s.run().months.size(); ++mi) {
            AreaBattery ab{};
            ab.area = a;
            ab.month = s.run().months[mi];
            ab.value = identify_battery(s, in, types, nominal_mw, full, a, mi);
            ab.refined = refine_battery(s, in, types, nominal_mw, full, a, mi, ab.value);
            std::vector<Battery> parts, refined_parts;
            for (const HeaterSample& r : replicas) {
                parts.push_back(identify_battery(s, in, types, nominal_mw, r, a, mi));
                refined_parts.push_back(
                    refine_battery(s, in, types, nominal_mw, r, a, mi, parts.back()));
            }
            set_intervals(ab.value, parts, interval, ab.lo, ab.hi);
            set_intervals(ab.refined, refined_parts, interval, ab.refined_lo, ab.refined_hi);
            out.push_back(ab);
        }
    return out;
}

const AreaBattery& battery_of(const std::vector<AreaBattery>& batteries, std::size_t area,
                              int month) {
    for (const AreaBattery& b : batteries)
        if (b.area == area && b.month == month) return b;
    throw std::logic_error("battery_of: no battery of that area and month");
}

}  // namespace ewhflex
