#include "scenario_override.hpp"

#include <algorithm>
#include <vector>

#include "input_error.hpp"
#include "scenario_toml.hpp"
#include "suggest.hpp"

namespace ewhflex {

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

}  // namespace ewhflex
