#include "products.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <map>

#include "condition_kinds.hpp"
#include "data_location.hpp"
#include "dispatch_table.hpp"
#include "input_error.hpp"
#include "scenario.hpp"
#include "scenario_toml.hpp"
#include "suggest.hpp"

namespace ewhflex {
namespace {

const std::vector<std::string>& product_keys() {
    static const std::vector<std::string> keys{
        "title",      "market_direction", "directions", "window_min",          "start_min",
        "band_min",   "start_step_min",   "min_mw",     "full_activation_min", "confidence",
        "rebound_cap"};
    return keys;
}

// Reads a product file's keys, each with its type and range, failing at its line.
class ProductReader {
  public:
    ProductReader(const std::filesystem::path& file, const toml::table& root)
        : file_(file.string()), root_(root) {
        for (const auto& [key, node] : root) {
            const std::string k(key.str());
            if (std::find(product_keys().begin(), product_keys().end(), k) == product_keys().end())
                fail(node, "unknown key " + quote_value(k) + did_you_mean(k, product_keys()) +
                               "; expected one of: " +
                               fmt::format("{}", fmt::join(product_keys(), ", ")));
        }
    }

    bool has(const char* key) const { return root_.contains(key); }

    std::string text(const char* key, std::string fallback) const {
        const toml::node* n = root_.get(key);
        if (!n) return fallback;
        if (!n->is_string()) fail(*n, fmt::format("{} must be a string", key));
        return std::string(**n->as_string());
    }

    double number(const char* key, double lo, double hi, double fallback) const {
        const toml::node* n = root_.get(key);
        if (!n) return fallback;
        const std::optional<double> v = n->value<double>();
        if (!v || n->is_boolean()) fail(*n, fmt::format("{} must be a number", key));
        if (!(*v >= lo && *v <= hi))
            fail(*n, fmt::format("{} = {} is out of range, expected {} to {}", key, *v, lo, hi));
        return *v;
    }

    // A number of minutes that must be whole (a 1-minute step has no fractions of a minute).
    int whole_minutes(const char* key, int lo, int hi, int fallback) const {
        const double v = number(key, lo, hi, fallback);
        if (v != double(int(v))) fail(key, fmt::format("{} = {} must be whole minutes", key, v));
        return int(v);
    }

    std::vector<int> integers(const char* key, int lo, int hi) const {
        const toml::node* n = root_.get(key);
        std::vector<int> out;
        if (!n) return out;
        for (const toml::node& e : list(*n, fmt::format("{} must be a list of integers", key))) {
            const std::optional<std::int64_t> v =
                e.is_integer() ? e.value<std::int64_t>() : std::nullopt;
            if (!v) fail(e, fmt::format("{} must be a list of integers", key));
            if (*v < lo || *v > hi)
                fail(e, fmt::format("{} has {}, out of range, expected {} to {}", key, *v, lo, hi));
            out.push_back(int(*v));
        }
        return out;
    }

    std::vector<std::string> strings(const char* key) const {
        const toml::node* n = root_.get(key);
        std::vector<std::string> out;
        if (!n) return out;
        for (const toml::node& e : list(*n, fmt::format("{} must be a list of strings", key))) {
            if (!e.is_string()) fail(e, fmt::format("{} must be a list of strings", key));
            out.emplace_back(**e.as_string());
        }
        return out;
    }

    // The node as an array, or the failure `message` at its line.
    const toml::array& list(const toml::node& n, const std::string& message) const {
        if (const toml::array* a = n.as_array()) return *a;
        fail(n, message);
    }

    [[noreturn]] void fail(const toml::node& n, const std::string& message) const {
        throw InputError(file_, int(n.source().begin.line), int(n.source().begin.column), message);
    }
    [[noreturn]] void fail(const char* key, const std::string& message) const {
        if (const toml::node* n = root_.get(key)) fail(*n, message);
        throw InputError(file_, 0, 0, message);
    }

  private:
    std::string file_;
    const toml::table& root_;
};

std::vector<int> product_starts(const ProductReader& r, int window) {
    if (r.has("start_min") == r.has("band_min"))
        r.fail(r.has("start_min") ? "start_min" : "window_min",
               "give either start_min (a list of starts) or band_min = [first, last] with "
               "start_step_min");
    if (r.has("start_min")) {
        std::vector<int> starts = r.integers("start_min", 0, 1439);
        if (starts.empty()) r.fail("start_min", "start_min is empty; expected one or more starts");
        std::sort(starts.begin(), starts.end());
        starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
        return starts;
    }
    const std::vector<int> band = r.integers("band_min", 0, 1439);
    if (band.size() != 2 || band[0] > band[1])
        r.fail("band_min", "band_min must be [first, last] minutes of the day, first <= last");
    const int step = r.whole_minutes("start_step_min", 1, 1440, 60);
    std::vector<int> starts;
    // Every start whose whole window lies inside the band (band_min's last minute included).
    for (int m = band[0]; m + window - 1 <= band[1]; m += step) starts.push_back(m);
    if (starts.empty())
        r.fail("band_min", fmt::format("no window of {} min fits in band_min = [{}, {}]", window,
                                       band[0], band[1]));
    return starts;
}

// The presets of the data folder in use (their names, sorted), for a preset not found.
std::vector<std::string> preset_names(const std::filesystem::path& folder) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(folder, ec))
        if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string not_found_message(const std::string& name, const std::filesystem::path& file,
                              bool preset) {
    std::string message = fmt::format("dispatch.products: product {} not found: no file {}",
                                      quote_value(name), printable(file.string()));
    if (!preset) return message + " (a path is relative to the scenario's folder)";
    const std::vector<std::string> presets = preset_names(file.parent_path());
    return message + did_you_mean(name, presets) + "; presets: " +
           (presets.empty() ? std::string("none") : fmt::format("{}", fmt::join(presets, ", ")));
}

}  // namespace

Product load_product(const std::filesystem::path& file) {
    const toml::table root = parse_toml_file(file);
    const ProductReader r(file, root);
    Product p;
    p.file = file;
    p.name = file.stem().string();
    p.title = r.text("title", p.name);
    p.market_direction = r.text("market_direction", "");
    if (!r.has("directions"))
        r.fail("directions", "directions is missing; expected e.g. [\"down\"]");
    for (const std::string& d : r.strings("directions")) {
        const DirectionKind* kind = find_direction(d);
        if (!kind)
            r.fail("directions",
                   fmt::format("directions contains {}; expected \"up\" or \"down\" "
                               "(the fleet's direction: up = more consumption; a market's upward "
                               "regulation, less consumption, is \"down\")",
                               quote_value(d)));
        if (std::find(p.directions.begin(), p.directions.end(), kind->direction) ==
            p.directions.end())
            p.directions.push_back(kind->direction);
    }
    if (p.directions.empty())
        r.fail("directions", "directions is empty; expected \"up\" or \"down\"");
    if (!r.has("window_min")) r.fail("window_min", "window_min is missing");
    p.window_min = r.whole_minutes("window_min", 1, 1440, 60);
    p.starts = product_starts(r, p.window_min);
    p.min_mw = r.number("min_mw", 0, 1e6, 1.0);
    p.confidence = r.number("confidence", 0.5, 0.999, 0.95);
    p.full_activation_min = r.number("full_activation_min", 0, 1440, 15.0);
    p.rebound_cap = r.number("rebound_cap", -1, 10, -1.0);
    if (p.rebound_cap != -1.0 && p.rebound_cap < 0.0)
        r.fail("rebound_cap", "rebound_cap must be -1 (free release) or a share from 0 to 10");
    return p;
}

std::vector<Product> scenario_products(const Scenario& s) {
    std::vector<Product> out;
    if (!s.dispatch().present) return out;
    const std::filesystem::path dir = s.file.parent_path().empty() ? "." : s.file.parent_path();
    for (const std::string& name : s.dispatch().dispatch_products) {
        const bool preset = name.find('/') == std::string::npos && !name.ends_with(".toml");
        const std::filesystem::path file =
            preset ? data_dir().path / "products" / (name + ".toml") : dir / name;
        if (!std::filesystem::is_regular_file(file)) {
            const Scenario::Source where = s.source_of("dispatch.products");
            throw InputError(where.where, where.line, 0, not_found_message(name, file, preset),
                             "dispatch.products");
        }
        out.push_back(load_product(file));
        for (std::size_t i = 0; i + 1 < out.size(); ++i)
            if (out[i].name == out.back().name) {
                const Scenario::Source where = s.source_of("dispatch.products");
                throw InputError(where.where, where.line, 0,
                                 "dispatch.products: product " + quote_value(out.back().name) +
                                     " is listed twice (products.csv names a product by its "
                                     "file's stem)",
                                 "dispatch.products");
            }
    }
    return out;
}

}  // namespace ewhflex
