#include "result_tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "flexibility_table.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "scenario_params.hpp"
#include "sha256.hpp"
#include "table_columns.hpp"
#include "water_constants.hpp"

namespace ewhflex {
namespace {

std::string clock(int minute) {
    return fmt::format("{:02d}:{:02d}", minute / 60, minute % 60);
}

}  // namespace

namespace {

struct ProfileRow {
    const Scenario& s;
    const AreaMonth& am;
    int minute;
};

const Columns<ProfileRow>& profile_columns() {
    using R = ProfileRow;
    static const Columns<R> columns{
        key_label<R>("area", [](const R& r) { return r.s.run().areas[r.am.area]; }),
        key_integer<R>("month", "", [](const R& r) { return r.am.month; }),
        key_integer<R>("minute", "min", [](const R& r) { return r.minute; }),
        fixed6<R>("base_mw", "MW", [](const R& r) { return r.am.profile_mw[BASE][r.minute]; }),
        fixed6<R>("max_mw", "MW", [](const R& r) { return r.am.profile_mw[MAX][r.minute]; }),
        fixed6<R>("min_mw", "MW", [](const R& r) { return r.am.profile_mw[MIN][r.minute]; }),
        fixed6<R>("base_se_mw", "MW",
                  [](const R& r) { return r.am.profile_se_mw[BASE][r.minute]; }),
        fixed6<R>("max_se_mw", "MW", [](const R& r) { return r.am.profile_se_mw[MAX][r.minute]; }),
        fixed6<R>("min_se_mw", "MW", [](const R& r) { return r.am.profile_se_mw[MIN][r.minute]; }),
    };
    return columns;
}

struct FlexRow {
    const Scenario& s;
    const AreaMonth& am;
    const DirectionKind& d;
    const FlexPoint& p;
};

const Columns<FlexRow>& flexibility_columns() {
    using R = FlexRow;
    static const Columns<R> columns{
        key_label<R>("area", [](const R& r) { return r.s.run().areas[r.am.area]; }),
        key_integer<R>("month", "", [](const R& r) { return r.am.month; }),
        key_label<R>("direction", [](const R& r) { return r.d.name; }),
        key_integer<R>("window_min", "min", [](const R& r) { return r.p.window_min; }),
        key_integer<R>("start_min", "min", [](const R& r) { return r.p.start_min; }),
        fixed6<R>("flex_mw", "MW", [](const R& r) { return r.p.flex_mw; }),
        fixed6<R>("raw_min_mw", "MW", [](const R& r) { return r.p.raw_min_mw; }),
        fixed6<R>("flex_lo_mw", "MW", [](const R& r) { return r.p.flex_lo_mw(); }),
        fixed6<R>("flex_hi_mw", "MW", [](const R& r) { return r.p.flex_hi_mw(); }),
        fixed6<R>("energy_mwh", "MWh", [](const R& r) { return r.p.energy_mwh; }),
        fixed6<R>("flex_corrected_mw", "MW", [](const R& r) { return r.p.flex_corrected_mw(); }),
    };
    return columns;
}

// One sub-aggregate (area, type) in one month.
struct SubaggregateRow {
    const Scenario& s;
    const Inputs& in;
    const ModelRun& r;
    std::size_t area, type, month_index;
    double nominal_mw;

    const SetPoints& set_points() const {
        return r.set_points.at(r.types[type].ewh_class, month_index);
    }
    const ConditionTally& tally(int kind) const { return r.tallies(type, month_index, kind); }
};

const Columns<SubaggregateRow>& subaggregate_columns() {
    using R = SubaggregateRow;
    // T_0^min and the set-points to 1e-4 degC, as the paper gives them.
    const auto celsius4 = [](std::string_view name, auto get) {
        return fixed<R>(name, "degC", 4, get);
    };
    static const Columns<R> columns{
        key_label<R>("area", [](const R& r) { return r.s.run().areas[r.area]; }),
        key_label<R>("zone", [](const R& r) { return r.in.zones[r.r.types[r.type].zone]; }),
        key_label<R>("class",
                     [](const R& r) { return r.in.classes[r.r.types[r.type].ewh_class].name; }),
        key_integer<R>("month", "", [](const R& r) { return r.s.run().months[r.month_index]; }),
        fixed6<R>("nominal_mw", "MW", [](const R& r) { return r.nominal_mw; }),
        celsius4("t0min_c", [](const R& r) { return r.set_points().t0min_c; }),
        celsius4("tsp_min_unclamped_c", [](const R& r) { return r.set_points().min_unclamped_c; }),
        celsius4("tsp_min_c", [](const R& r) { return r.set_points().min_c; }),
        fixed6<R>("duty_base", "1", [](const R& r) { return mean_duty(r.tally(BASE), r.s.run()); }),
        fixed6<R>("duty_max", "1", [](const R& r) { return mean_duty(r.tally(MAX), r.s.run()); }),
        fixed6<R>("duty_min", "1", [](const R& r) { return mean_duty(r.tally(MIN), r.s.run()); }),
        fixed6<R>("cold_share_base", "1", [](const R& r) { return cold_share(r.tally(BASE)); }),
        fixed6<R>("cold_share_max", "1", [](const R& r) { return cold_share(r.tally(MAX)); }),
        fixed6<R>("cold_share_min", "1", [](const R& r) { return cold_share(r.tally(MIN)); }),
    };
    return columns;
}

// One operating condition of an area and month, its figures summed over the types.
struct EnergyRow {
    const Scenario& s;
    const AreaMonth& am;
    int condition;
    double energy_mwh, cold_episode_share;
};

const Columns<EnergyRow>& energy_columns() {
    using R = EnergyRow;
    static const Columns<R> columns{
        key_label<R>("area", [](const R& r) { return r.s.run().areas[r.am.area]; }),
        key_integer<R>("month", "", [](const R& r) { return r.am.month; }),
        key_label<R>("operating_condition",
                     [](const R& r) { return CONDITION_KINDS[std::size_t(r.condition)].name; }),
        fixed6<R>("daily_energy_mwh", "MWh", [](const R& r) { return r.energy_mwh; }),
        fixed6<R>("cold_episode_share", "1", [](const R& r) { return r.cold_episode_share; }),
    };
    return columns;
}

}  // namespace

const std::vector<ColumnInfo>& profiles_column_infos() {
    return declared_infos<profile_columns>();
}
const std::vector<ColumnInfo>& flexibility_column_infos() {
    return declared_infos<flexibility_columns>();
}
const std::vector<ColumnInfo>& subaggregates_column_infos() {
    return declared_infos<subaggregate_columns>();
}
const std::vector<ColumnInfo>& energy_column_infos() {
    return declared_infos<energy_columns>();
}

std::string profiles_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const AreaMonth& am : r.area_months)
        for (int m = 0; m < kernels::MINUTES_PER_DAY; ++m)
            append_row(out, profile_columns(), ProfileRow{s, am, m});
    return out;
}

std::string flexibility_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const AreaMonth& am : r.area_months)
        for (const DirectionKind& d : DIRECTION_KINDS)
            for (const FlexPoint& p : am.flex[std::size_t(d.direction)])
                append_row(out, flexibility_columns(), FlexRow{s, am, d, p});
    return out;
}

std::string subaggregates_rows(const Scenario& s, const Inputs& in, const ModelRun& r) {
    std::string out;
    for (std::size_t a = 0; a < s.run().areas.size(); ++a)
        for (std::size_t t = 0; t < r.types.size(); ++t) {
            const double nominal = r.nominal_mw(Eigen::Index(a), Eigen::Index(t));
            if (nominal <= 0.0) continue;  // the area has no heaters of this zone
            for (std::size_t mi = 0; mi < s.run().months.size(); ++mi)
                append_row(out, subaggregate_columns(),
                           SubaggregateRow{s, in, r, a, t, mi, nominal});
        }
    return out;
}

std::string energy_rows(const Scenario& s, const Inputs& in, const ModelRun& r) {
    std::string out;
    for (const AreaMonth& am : r.area_months) {
        const std::size_t mi =
            std::size_t(std::find(s.run().months.begin(), s.run().months.end(), am.month) -
                        s.run().months.begin());
        for (int oc = 0; oc < OPERATING_CONDITIONS; ++oc) {
            double energy_mwh = 0.0;
            for (double p : am.profile_mw[oc]) energy_mwh += p / 60.0;
            // Episodes of the area's real heaters: each type stands for nominal / P^n heaters.
            double episodes = 0.0, cold = 0.0;
            for (std::size_t t = 0; t < r.types.size(); ++t) {
                const double heaters = r.nominal_mw(Eigen::Index(am.area), Eigen::Index(t)) /
                                       in.classes[r.types[t].ewh_class].power_w;
                episodes += heaters * double(r.tallies(t, mi, oc).episodes);
                cold += heaters * double(r.tallies(t, mi, oc).cold_episodes);
            }
            append_row(out, energy_columns(),
                       EnergyRow{s, am, oc, energy_mwh, episodes > 0.0 ? cold / episodes : 0.0});
        }
    }
    return out;
}

std::string resolved_parameters_json(const Scenario& s) {
    nlohmann::ordered_json sc;
    sc["file"] = s.file.string();
    // What the scenario holds, so that run.json's "scenario" reads back as this scenario
    // ([activation] only when the run has events).
    for (const ScenarioParam& p : scenario_params())
        if (scenario_holds(p, s))
            sc[p.table][p.key] = nlohmann::ordered_json::parse(param_value_json(p, s));
    sc["constants"] = {{"step_s", s.water().step_s},
                       {"water_specific_heat_j_per_kg_c", s.water().water_specific_heat},
                       {"water_density_kg_per_l", s.water().water_density}};
    // Paths that are not UTF-8 are refused when read; `replace` keeps dump() from throwing.
    return sc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string run_fingerprint(const Scenario& s, const Inputs& in) {
    // [activation] is in the resolved parameters exactly when the run has events.
    std::string text =
        std::string("ewhflex ") + EWHFLEX_VERSION + "\n" + resolved_parameters_json(s) + "\n";
    for (const auto& c : in.checksums) text += c.role + " " + c.sha256 + "\n";
    return sha256_hex(text);
}

std::string run_json(const Scenario& s, const Inputs& in, const ModelRun& r, const RunInfo& info) {
    nlohmann::ordered_json j;
    j["version"] = EWHFLEX_VERSION;
    j["seed"] = s.run().seed;
    j["heaters"] = s.run().heaters;
    j["replicas"] = replicas_used(s.run());
    j["threads"] = info.threads;
    j["threads_requested"] = info.threads_requested;
    j["ranks"] = info.ranks;
    j["kernel"] = info.kernel;
    j["wall_seconds"] = info.wall_seconds;
    j["scenario"] = nlohmann::ordered_json::parse(resolved_parameters_json(s));
    nlohmann::ordered_json parameters;
    for (const ScenarioParam& p : scenario_params()) {
        nlohmann::ordered_json d{
            {"label", p.label}, {"unit", p.unit}, {"type", p.type()}, {"simulation", p.simulation}};
        if (p.has_range()) d["range"] = {p.lo, p.hi};
        parameters[p.name()] = d;
    }
    // What each "table.key" is, for the plots' axis labels (tools/plot.py).
    j["parameters"] = parameters;
    nlohmann::ordered_json classes = nlohmann::ordered_json::array();
    for (const EwhClass& c : in.classes)
        classes.push_back({{"class", c.name},
                           {"capacity_l", c.capacity_l},
                           {"power_w", c.power_w},
                           {"shell_resistance_c_per_w", c.shell_resistance_c_per_w},
                           {"diffusion_percent", c.diffusion_percent}});
    j["classes"] = classes;
    j["quarter_volume_p99_l"] = r.quarter_p99_l;
    nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
    for (const auto& c : in.checksums)
        inputs.push_back({{"role", c.role}, {"path", c.path}, {"sha256", c.sha256}});
    j["inputs"] = inputs;
    return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string run_summary(const Scenario& s, const ModelRun& r) {
    std::string out;
    out += fmt::format("{:<12} {:>5} {:>12} {:>22} {:>22}\n", "area", "month", "mean base MW",
                       "peak up MW (start)", "peak down MW (start)");
    for (const AreaMonth& am : r.area_months) {
        double mean = 0.0;
        for (double v : am.profile_mw[BASE]) mean += v;
        mean /= kernels::MINUTES_PER_DAY;
        // Peaks for the shortest window, the most favourable case of Figs. 3-6.
        auto peak = [&](const std::vector<FlexPoint>& pts) {
            const int shortest = *std::min_element(s.flexibility().windows_min.begin(),
                                                   s.flexibility().windows_min.end());
            const FlexPoint* best = nullptr;
            for (const FlexPoint& p : pts)
                if (p.window_min == shortest && (!best || p.flex_mw > best->flex_mw)) best = &p;
            return fmt::format("{:.1f} ({})", best->flex_mw, clock(best->start_min));
        };
        out += fmt::format("{:<12} {:>5} {:>12.1f} {:>22} {:>22}\n", s.run().areas[am.area],
                           am.month, mean, peak(am.flex[std::size_t(Direction::Up)]),
                           peak(am.flex[std::size_t(Direction::Down)]));
    }
    return out;
}

}  // namespace ewhflex
