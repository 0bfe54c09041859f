#include "result_tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "csv_write.hpp"
#include "scenario_params.hpp"
#include "sha256.hpp"

namespace ewhflex {
namespace {

std::string clock(int minute) {
    return fmt::format("{:02d}:{:02d}", minute / 60, minute % 60);
}

}  // namespace

std::string profiles_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const AreaMonth& am : r.area_months)
        for (int m = 0; m < kernels::MINUTES_PER_DAY; ++m)
            out += fmt::format(
                "{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", csv_cell(s.areas[am.area]),
                am.month, m, am.profile_mw[BASE][m], am.profile_mw[MAX][m], am.profile_mw[MIN][m],
                am.profile_se_mw[BASE][m], am.profile_se_mw[MAX][m], am.profile_se_mw[MIN][m]);
    return out;
}

std::string flexibility_rows(const Scenario& s, const ModelRun& r) {
    std::string out;
    for (const AreaMonth& am : r.area_months)
        for (const DirectionKind& d : DIRECTION_KINDS)
            for (const FlexPoint& p : am.flex[std::size_t(d.direction)])
                out += fmt::format("{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n",
                                   csv_cell(s.areas[am.area]), am.month, d.name, p.window_min,
                                   p.start_min, p.flex_mw, p.raw_min_mw, p.flex_lo_mw(),
                                   p.flex_hi_mw(), p.energy_mwh, p.flex_corrected_mw());
    return out;
}

std::string subaggregates_rows(const Scenario& s, const Inputs& in, const ModelRun& r) {
    std::string out;
    for (std::size_t a = 0; a < s.areas.size(); ++a)
        for (std::size_t t = 0; t < r.types.size(); ++t) {
            const double nominal = r.nominal_mw(Eigen::Index(a), Eigen::Index(t));
            if (nominal <= 0.0) continue;  // the area has no heaters of this zone
            const SubaggregateType& type = r.types[t];
            for (std::size_t mi = 0; mi < s.months.size(); ++mi) {
                const SetPoints& sp = r.set_points.at(type.ewh_class, mi);
                const auto tally = [&](int kind) -> const ConditionTally& {
                    return r.tallies(t, mi, kind);
                };
                out += fmt::format(
                    "{},{},{},{},{:.6f},{:.4f},{:.4f},{:.4f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},"
                    "{:.6f}\n",
                    csv_cell(s.areas[a]), csv_cell(in.zones[type.zone]),
                    csv_cell(in.classes[type.ewh_class].name), s.months[mi], nominal, sp.t0min_c,
                    sp.min_unclamped_c, sp.min_c, mean_duty(tally(BASE), s),
                    mean_duty(tally(MAX), s), mean_duty(tally(MIN), s), cold_share(tally(BASE)),
                    cold_share(tally(MAX)), cold_share(tally(MIN)));
            }
        }
    return out;
}

std::string energy_rows(const Scenario& s, const Inputs& in, const ModelRun& r) {
    std::string out;
    for (const AreaMonth& am : r.area_months) {
        const std::size_t mi =
            std::size_t(std::find(s.months.begin(), s.months.end(), am.month) - s.months.begin());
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
            out += fmt::format("{},{},{},{:.6f},{:.6f}\n", csv_cell(s.areas[am.area]), am.month,
                               CONDITION_KINDS[std::size_t(oc)].name, energy_mwh,
                               episodes > 0.0 ? cold / episodes : 0.0);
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
    sc["constants"] = {{"step_s", s.step_s},
                       {"water_specific_heat_j_per_kg_c", s.water_specific_heat},
                       {"water_density_kg_per_l", s.water_density}};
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
    j["seed"] = s.seed;
    j["heaters"] = s.heaters;
    j["replicas"] = replicas_used(s);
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
            const int shortest = *std::min_element(s.windows_min.begin(), s.windows_min.end());
            const FlexPoint* best = nullptr;
            for (const FlexPoint& p : pts)
                if (p.window_min == shortest && (!best || p.flex_mw > best->flex_mw)) best = &p;
            return fmt::format("{:.1f} ({})", best->flex_mw, clock(best->start_min));
        };
        out += fmt::format("{:<12} {:>5} {:>12.1f} {:>22} {:>22}\n", s.areas[am.area], am.month,
                           mean, peak(am.flex[std::size_t(Direction::Up)]),
                           peak(am.flex[std::size_t(Direction::Down)]));
    }
    return out;
}

}  // namespace ewhflex
