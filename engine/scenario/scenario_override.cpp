#include "scenario_override.hpp"

#include <algorithm>
#include <charconv>
#include <map>
#include <vector>

#include "input_error.hpp"
#include "scenario.hpp"
#include "scenario_params.hpp"
#include "scenario_toml.hpp"
#include "suggest.hpp"

namespace ewhflex {
namespace {

// One item of a command-line value: a whole number or a number when the whole text reads as
// one, else the text.
std::unique_ptr<toml::node> item_node(const std::string& item, bool text_only,
                                      const std::string& option) {
    if (!text_only) {
        const char* end = item.data() + item.size();
        std::int64_t whole = 0;
        const auto [ptr, ec] = std::from_chars(item.data(), end, whole);
        if (ptr == end && ec == std::errc::result_out_of_range)
            throw InputError(option, 0, 0, beyond_64_bits(quote_value(item)));
        if (ptr == end && ec == std::errc{})
            return std::make_unique<toml::value<std::int64_t>>(whole);
        double number = 0;
        const auto [nptr, nec] = std::from_chars(item.data(), end, number);
        if (nptr == end && nec == std::errc{}) return std::make_unique<toml::value<double>>(number);
    }
    return std::make_unique<toml::value<std::string>>(item);
}

}  // namespace

std::pair<std::string, std::string> split_override_key(const std::string& dotted,
                                                       const toml::node& at,
                                                       const std::string& file) {
    const auto dot = dotted.find('.');
    std::vector<std::string> all;
    for (const auto& [table, keys] : scenario_schema())
        for (const auto& k : keys) all.push_back(table + "." + k);
    if (dot == std::string::npos || std::find(all.begin(), all.end(), dotted) == all.end())
        throw InputError(file, int(at.source().begin.line), int(at.source().begin.column),
                         quote_value(dotted) + " is not a scenario parameter" +
                             did_you_mean(dotted, all) +
                             "; expected \"table.key\", e.g. \"room.cooled_share\"");
    return {dotted.substr(0, dot), dotted.substr(dot + 1)};
}

std::unique_ptr<toml::node> resolve_override(const std::string& table, const toml::node& value,
                                             const std::filesystem::path& dir) {
    if (table == "data" && value.is_string())
        return std::make_unique<toml::value<std::string>>(
            std::filesystem::absolute(dir / *value.value<std::string>())
                .lexically_normal()
                .string());
    return std::unique_ptr<toml::node>(value.visit(
        [](const auto& v) -> toml::node* { return new std::remove_cvref_t<decltype(v)>(v); }));
}

void assign_override(toml::table& root, const std::string& table, const std::string& key,
                     const toml::node& value) {
    if (!root.contains(table)) root.insert(table, toml::table{});
    toml::table* t = root[table].as_table();
    value.visit([&](const auto& v) { t->insert_or_assign(key, v); });
}

std::shared_ptr<const toml::node> override_from_text(const ScenarioParam& p,
                                                     const std::string& text,
                                                     const std::string& option) {
    const std::string type = p.type();
    const bool text_only = type == "list of strings" || type == "file";
    if (!type.starts_with("list") && !type.starts_with("pair"))
        return item_node(text, text_only, option);
    auto list = std::make_shared<toml::array>();
    for (std::size_t begin = 0; begin <= text.size();) {
        const auto comma = std::min(text.find(',', begin), text.size());
        if (comma > begin)
            item_node(text.substr(begin, comma - begin), text_only, option)
                ->visit([&](const auto& v) { list->push_back(v); });
        begin = comma + 1;
    }
    return list;
}

std::string beyond_64_bits(const std::string& shown) {
    return "value " + shown + " is out of range; expected a whole number of at most 64 bits";
}

Scenario scenario_with_overrides(toml::table root, const std::filesystem::path& file,
                                 const std::vector<ScenarioOverride>& overrides) {
    std::map<std::string, Scenario::Source> given;
    for (const ScenarioOverride& o : overrides) {
        assign_override(root, o.table, o.key, *o.value);
        given[o.table + "." + o.key] = o.at;
    }
    return scenario_from_table(root, file, given);
}

}  // namespace ewhflex
