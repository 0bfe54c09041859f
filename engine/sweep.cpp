#include "sweep.hpp"

#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "event_tables.hpp"
#include "file_text.hpp"
#include "input_error.hpp"
#include "model_run.hpp"
#include "output_dir.hpp"
#include "result_tables.hpp"
#include "scenario_params.hpp"
#include "scenario_toml.hpp"
#include "sha256.hpp"
#include "suggest.hpp"

namespace ewhflex {
namespace {

// The per-case tables that the sweep combines, in this order.
const std::vector<std::string> TABLES{"profiles.csv", "flexibility.csv", "subaggregates.csv",
                                      "energy.csv"};
const char* DONE_MARKER = "case.json";  // staged last: its presence means the case is complete

using NodePtr = std::unique_ptr<toml::node>;

std::string display(const toml::node& value) {
    if (const toml::array* a = value.as_array()) {
        std::string s;
        for (const toml::node& e : *a) {
            if (!s.empty()) s += ';';
            s += display(e);
        }
        return s;
    }
    if (value.is_string()) return *value.value<std::string>();
    std::ostringstream out;
    if (value.is_floating_point())
        out << *value.value<double>();
    else if (value.is_integer())
        out << *value.value<std::int64_t>();
    else if (value.is_boolean())
        out << (*value.value<bool>() ? "true" : "false");
    return out.str();
}

// A dotted key "table.key" of the scenario schema; errors point into the sweep file.
std::pair<std::string, std::string> split_key(const std::string& dotted, const toml::node& at,
                                              const std::string& file) {
    const auto fail = [&](const std::string& msg) {
        throw InputError(file, int(at.source().begin.line), int(at.source().begin.column), msg);
    };
    const auto dot = dotted.find('.');
    std::vector<std::string> all;
    for (const auto& [table, keys] : scenario_schema())
        for (const auto& k : keys) all.push_back(table + "." + k);
    if (dot == std::string::npos || !scenario_schema().contains(dotted.substr(0, dot)) ||
        std::find(all.begin(), all.end(), dotted) == all.end())
        fail("'" + dotted + "' is not a scenario parameter" + did_you_mean(dotted, all) +
             "; expected \"table.key\", e.g. \"room.cooled_share\"");
    return {dotted.substr(0, dot), dotted.substr(dot + 1)};
}

// Data paths in the sweep are relative to the sweep file; make them absolute so that the
// base scenario's folder does not change their meaning.
NodePtr resolve(const std::string& table, const toml::node& value,
                const std::filesystem::path& sweep_dir) {
    if (table == "data" && value.is_string())
        return NodePtr(new toml::value<std::string>(
            std::filesystem::absolute(sweep_dir / *value.value<std::string>())
                .lexically_normal()
                .string()));
    return NodePtr(value.visit(
        [](const auto& v) -> toml::node* { return new std::remove_cvref_t<decltype(v)>(v); }));
}

void assign(toml::table& root, const std::string& table, const std::string& key,
            const toml::node& value) {
    if (!root.contains(table)) root.insert(table, toml::table{});
    toml::table* t = root[table].as_table();
    value.visit([&](const auto& v) { t->insert_or_assign(key, v); });
}

std::string case_folder(int index) {
    return fmt::format("{:04d}", index);
}

// The rows of a per-case table with the case and swept values in front.
void append_rows(std::string& out, const std::string& table_text, const std::string& prefix) {
    std::istringstream lines(table_text);
    std::string line;
    std::getline(lines, line);  // header
    while (std::getline(lines, line)) out += prefix + line + "\n";
}

}  // namespace

std::string case_values(const Sweep& sweep, const SweepCase& c) {
    std::vector<std::string> pairs;
    for (std::size_t a = 0; a < sweep.axes.size(); ++a)
        pairs.push_back(sweep.axes[a] + " = " + c.values[a]);
    return fmt::format("{}", fmt::join(pairs, ", "));
}

Sweep load_sweep(const std::filesystem::path& file, const std::function<void(Scenario&)>& adjust) {
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(name, 0, 0, "sweep file not found");
    const toml::table root = parse_toml_file(file);
    const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
    for (const auto& [key, node] : root) {
        const std::string k(key.str());
        if (k != "scenario" && k != "set" && k != "axes")
            throw InputError(name, int(node.source().begin.line), int(node.source().begin.column),
                             "unknown key '" + k + "'" +
                                 did_you_mean(k, {"scenario", "set", "axes"}) +
                                 "; expected scenario = \"BASE.toml\", [set] and [axes]");
    }
    const auto base_name = root["scenario"].value<std::string>();
    if (!base_name)
        throw InputError(name, 0, 0, "expected scenario = \"BASE.toml\" (the base scenario file)");
    const std::filesystem::path base_path = (dir / *base_name).lexically_normal();
    std::error_code ec2;
    if (!std::filesystem::is_regular_file(base_path, ec2))
        throw InputError(name, int(root["scenario"].node()->source().begin.line), 0,
                         "scenario = '" + *base_name + "': file not found (resolved to " +
                             base_path.string() + ")");
    toml::table base = parse_toml_file(base_path);

    if (const toml::table* set = root["set"].as_table())
        for (const auto& [key, value] : *set) {
            const auto [table, k] = split_key(std::string(key.str()), value, name);
            assign(base, table, k, *resolve(table, value, dir));
        }

    Sweep sweep;
    sweep.file = file;
    std::vector<std::vector<NodePtr>> axis_values;
    std::vector<std::vector<std::string>> axis_display;  // as written in the sweep file
    std::vector<std::pair<std::string, std::string>> axis_keys;
    if (const toml::table* axes = root["axes"].as_table())
        for (const auto& [key, value] : *axes) {
            const std::string dotted(key.str());
            axis_keys.push_back(split_key(dotted, value, name));
            const toml::array* values = value.as_array();
            if (!values || values->empty())
                throw InputError(name, int(value.source().begin.line),
                                 int(value.source().begin.column),
                                 "axis '" + dotted + "' must be a non-empty array of values");
            sweep.axes.push_back(dotted);
            axis_values.emplace_back();
            axis_display.emplace_back();
            for (const toml::node& v : *values) {
                axis_values.back().push_back(resolve(axis_keys.back().first, v, dir));
                axis_display.back().push_back(display(v));
            }
        }

    std::size_t total = 1;
    for (const auto& v : axis_values) total *= v.size();
    std::string definition;
    for (std::size_t index = 0; index < total; ++index) {
        toml::table table = base;
        SweepCase c{int(index), {}, {}, {}};
        std::size_t rest = index;
        std::vector<std::size_t> pick(axis_values.size());
        for (std::size_t a = axis_values.size(); a-- > 0;) {
            pick[a] = rest % axis_values[a].size();
            rest /= axis_values[a].size();
        }
        for (std::size_t a = 0; a < axis_values.size(); ++a) {
            assign(table, axis_keys[a].first, axis_keys[a].second, *axis_values[a][pick[a]]);
            c.values.push_back(axis_display[a][pick[a]]);
        }
        try {
            c.scenario = scenario_from_table(table, base_path);
            adjust(c.scenario);
            c.inputs = load_inputs(c.scenario);
        } catch (const InputError& e) {
            throw InputError(
                name, 0, 0,
                "case " + std::to_string(index) + " (" + case_values(sweep, c) + "): " + e.what());
        }
        // With or without events is not a parameter value but the [activation] table's
        // presence.
        definition += parameters_key(c.scenario, c.inputs, false) +
                      (c.scenario.activation ? " activation" : "") + "\n";
        sweep.cases.push_back(std::move(c));
    }
    sweep.definition_sha256 = sha256_hex(definition);
    return sweep;
}

void run_sweep(const Sweep& sweep, const std::filesystem::path& out_dir,
               const kernels::Kernel& kernel, int threads, const SweepProgress& progress) {
    std::filesystem::create_directories(out_dir / "cases");
    const std::filesystem::path definition_file = out_dir / "sweep.json";
    nlohmann::ordered_json definition;
    definition["sweep"] = sweep.file.string();
    definition["definition_sha256"] = sweep.definition_sha256;
    definition["axes"] = sweep.axes;
    definition["cases"] = sweep.cases.size();
    if (std::filesystem::exists(definition_file)) {
        const auto previous = nlohmann::json::parse(read_file(definition_file), nullptr, false);
        if (previous.is_discarded() ||
            previous.value("definition_sha256", "") != sweep.definition_sha256)
            throw InputError(out_dir.string(), 0, 0,
                             "holds results of a different sweep definition (sweep.json "
                             "differs: parameters, data or overrides changed); refusing to mix "
                             "old and new results: use another --out folder or remove this one");
    } else {
        OutputDir top(out_dir);
        top.stage("sweep.json", definition.dump(2) + "\n");
        top.commit();
    }

    SimulationCache cache;
    int done = 0;
    for (const SweepCase& c : sweep.cases) {
        const std::filesystem::path folder = out_dir / "cases" / case_folder(c.index);
        const bool finished = std::filesystem::exists(folder / DONE_MARKER);
        if (!finished) {
            const auto start = std::chrono::steady_clock::now();
            Progress simulations;
            if (progress.on_simulation_done)
                simulations.on_simulation_done = [&](int done, int total) {
                    progress.on_simulation_done(c, done, total);
                };
            const ModelRun r = run_model(c.scenario, c.inputs, kernel, simulations, &cache);
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            OutputDir out(folder);
            out.stage("profiles.csv", profiles_csv(c.scenario, r));
            out.stage("flexibility.csv", flexibility_csv(c.scenario, r));
            out.stage("subaggregates.csv", subaggregates_csv(c.scenario, c.inputs, r));
            out.stage("energy.csv", energy_csv(c.scenario, c.inputs, r));
            if (c.scenario.activation) {
                out.stage("events.csv", events_csv(c.scenario, r));
                out.stage("activation.csv", activation_csv(c.scenario, r));
            }
            out.stage("run.json",
                      run_json(c.scenario, c.inputs, r, {threads, std::string(kernel.name), wall}));
            nlohmann::ordered_json marker;
            marker["case"] = c.index;
            marker["values"] = c.values;
            marker["definition_sha256"] = sweep.definition_sha256;
            out.stage(DONE_MARKER, marker.dump(2) + "\n");
            out.commit();
        }
        ++done;
        if (progress.on_case_done)
            progress.on_case_done(c, finished, done, int(sweep.cases.size()));
    }

    // The combined tables, assembled from the case folders in case order: the same bytes
    // whether the cases ran in this invocation or an earlier one.
    std::string columns = "case";
    for (const std::string& axis : sweep.axes) columns += "," + axis;
    std::string cases = columns + "\n";
    std::vector<std::string> tables = TABLES;
    if (!sweep.cases.empty() && sweep.cases.front().scenario.activation)
        tables.insert(tables.end(), {"events.csv", "activation.csv"});
    std::vector<std::string> combined(tables.size());
    for (const SweepCase& c : sweep.cases) {
        std::string prefix = std::to_string(c.index);
        for (const std::string& v : c.values) prefix += "," + v;
        cases += prefix + "\n";
        const std::filesystem::path folder = out_dir / "cases" / case_folder(c.index);
        for (std::size_t t = 0; t < tables.size(); ++t) {
            const std::string text = read_file(folder / tables[t]);
            if (combined[t].empty())
                combined[t] = columns + "," + text.substr(0, text.find('\n')) + "\n";
            append_rows(combined[t], text, prefix + ",");
        }
    }
    OutputDir top(out_dir);
    top.stage("cases.csv", cases);
    for (std::size_t t = 0; t < tables.size(); ++t) top.stage(tables[t], combined[t]);
    top.commit();
}

}  // namespace ewhflex
