#include "cli_support.hpp"

#include <algorithm>
#include <charconv>

#include "input_error.hpp"
#include "suggest.hpp"

namespace ewhflex {

std::optional<long long> whole_option(const std::string& option, const std::string& text,
                                      long long lo, long long hi) {
    if (text.empty()) return std::nullopt;
    long long value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    const std::string range = "expected " + std::to_string(lo) + " to " + std::to_string(hi);
    if (ec == std::errc::result_out_of_range)
        throw InputError(option, 0, 0, "value " + quote_value(text) + " is out of range; " + range);
    if (ec != std::errc{} || ptr != text.data() + text.size())
        throw InputError(option, 0, 0,
                         "value " + quote_value(text) + " is not a whole number; " + range);
    if (value < lo || value > hi)
        throw InputError(option, 0, 0, "value " + quote_value(text) + " is out of range; " + range);
    return value;
}

std::string cli_error_message(const CLI::ParseError& e) {
    const std::string what = printable(e.what());
    if (dynamic_cast<const CLI::ExtrasError*>(&e))
        return "command line: " + what +
               ": expected only the options of the command (ewhflex COMMAND --help)";
    if (dynamic_cast<const CLI::RequiredError*>(&e)) {
        if (what.find("subcommand") != std::string::npos)
            return "command line: no command given: expected run, sweep, battery or info (ewhflex "
                   "--help)";
        const auto space = what.find(' ');
        return what.substr(0, space) + ": required option missing: expected " +
               what.substr(0, space) + " VALUE (ewhflex COMMAND --help)";
    }
    if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
        const auto colon = what.find(':');
        if (colon != std::string::npos && what.find("missing") != std::string::npos)
            return what.substr(0, colon) + ": value missing: expected a value after the option";
    }
    // CLI11 already names the option in front ("--out: ...") when there is one.
    return "command line: " + what + ": expected the form of ewhflex COMMAND --help";
}

std::optional<std::string> unknown_command(const CLI::App& app, int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-') return std::nullopt;
    const std::string word = argv[1];
    std::vector<std::string> names;
    for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; }))
        names.push_back(command->get_name());
    if (std::find(names.begin(), names.end(), word) != names.end()) return std::nullopt;
    return "command line: unknown command " + quote_value(word) + did_you_mean(word, names) +
           "; expected run, sweep, battery or info (ewhflex --help)";
}

std::optional<std::string> empty_equals_value(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--") break;  // what follows is positional
        if (arg.starts_with("--") && arg.size() > 3 && arg.back() == '=' &&
            arg.find('=') == arg.size() - 1)
            return printable(std::string(arg.substr(0, arg.size() - 1))) +
                   ": empty value; expected a value after '=' (ewhflex COMMAND --help)";
    }
    return std::nullopt;
}

void refuse_empty_values(const CLI::App& command) {
    for (const CLI::Option* option : command.get_options()) {
        if (option->get_type_size() == 0) continue;  // a flag takes no value
        for (const std::string& value : option->results())
            if (value.empty())
                throw InputError(
                    option->get_name(), 0, 0,
                    "empty value; expected " + option->get_description() +
                        (option->get_required() ? std::string()
                                                : " (leave the option out for the default)"));
    }
    for (const CLI::App* sub : command.get_subcommands()) refuse_empty_values(*sub);
}

}  // namespace ewhflex
