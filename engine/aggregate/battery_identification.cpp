#include "battery_identification.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include "condition_kinds.hpp"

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
};

TypeWeights type_weights(const Scenario& s, const Inputs& in, const SubaggregateType& type,
                         double nominal_mw) {
    const EwhClass& c = in.classes[type.ewh_class];
    return {nominal_mw / (c.power_w * 1e-6), s.water_density * c.capacity_l * s.water_specific_heat,
            1.0 / c.shell_resistance_c_per_w};
}

// Leakage in 1/h: 3600 s/h times the real heaters' conductance over their heat capacity.
double leakage_per_h(const Scenario& s, const Inputs& in,
                     const std::vector<SubaggregateType>& types, const Eigen::MatrixXd& nominal_mw,
                     std::size_t area) {
    double conductance = 0.0, capacity = 0.0;
    for (std::size_t t = 0; t < types.size(); ++t) {
        const TypeWeights w =
            type_weights(s, in, types[t], nominal_mw(Eigen::Index(area), Eigen::Index(t)));
        conductance += w.real_heaters * w.conductance_w_k;
        capacity += w.real_heaters * w.capacity_j_k;
    }
    return capacity > 0.0 ? 3600.0 * conductance / capacity : 0.0;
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
        const TypeWeights w = type_weights(s, in, types[t], nominal);
        const double mwh_per_unit =
            w.real_heaters * w.capacity_j_k / BATTERY_UNITS_PER_K / sample.samples / JOULES_PER_MWH;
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
    b.alpha_per_h = leakage_per_h(s, in, types, nominal_mw, area);
    return b;
}

std::vector<AreaBattery> area_batteries(const Scenario& s, const Inputs& in,
                                        const std::vector<SubaggregateType>& types,
                                        const Eigen::MatrixXd& nominal_mw, const HeaterSample& full,
                                        const std::vector<HeaterSample>& replicas,
                                        const Interval& interval) {
    std::vector<AreaBattery> out;
    std::vector<double> values(replicas.size());
    for (std::size_t a = 0; a < s.areas.size(); ++a)
        for (std::size_t mi = 0; mi < s.months.size(); ++mi) {
            AreaBattery ab{
                a, s.months[mi], identify_battery(s, in, types, nominal_mw, full, a, mi), {}, {}};
            std::vector<Battery> parts;
            for (const HeaterSample& r : replicas)
                parts.push_back(identify_battery(s, in, types, nominal_mw, r, a, mi));
            ab.lo = ab.hi = ab.value;
            for (int h = 0; h < HOURS_PER_DAY; ++h)
                for (double BatteryHour::*figure : HOUR_FIGURES) {
                    for (std::size_t r = 0; r < parts.size(); ++r)
                        values[r] = parts[r].hours[std::size_t(h)].*figure;
                    const double half = interval.half_width(values);
                    ab.lo.hours[std::size_t(h)].*figure -= half;
                    ab.hi.hours[std::size_t(h)].*figure += half;
                }
            out.push_back(ab);
        }
    return out;
}

const Battery& battery_of(const std::vector<AreaBattery>& batteries, std::size_t area, int month) {
    for (const AreaBattery& b : batteries)
        if (b.area == area && b.month == month) return b.value;
    throw std::logic_error("battery_of: no battery of that area and month");
}

}  // namespace ewhflex
