// The one exception type for bad input: it names the file, the line (and column where it
// applies), the offending value and what was expected. The command line maps it to exit 2;
// the Python module raises it as ewhflex.InputError with the same parts.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace ewhflex {

class InputError : public std::runtime_error {
  public:
    // line and column are 1-based; 0 means "not applicable". `key` is the scenario parameter
    // ("table.key") whose value is at fault, when there is one: a sweep uses it to point at
    // the line of the sweep file that set the value.
    InputError(const std::string& file, int line, int column, const std::string& message,
               std::string key = {})
        : std::runtime_error(format(file, line, column, message)),
          file_(file),
          line_(line),
          column_(column),
          message_(message),
          key_(std::move(key)) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int column() const { return column_; }
    const std::string& message() const { return message_; }  // without the location
    const std::string& key() const { return key_; }

  private:
    static std::string format(const std::string& file, int line, int column,
                              const std::string& message);
    std::string file_;
    int line_, column_;
    std::string message_;
    std::string key_;
};

// A value as messages quote it: in single quotes, at most MAX_QUOTED_BYTES of it (a 100 MB
// cell must not make a 100 MB message), control bytes, quotes and bytes that are not UTF-8
// escaped as \xNN so the message stays one printable line.
inline constexpr std::size_t MAX_QUOTED_BYTES = 200;
std::string quote_value(std::string_view value);
// The same escaping without quotes and without the bound, for file names in messages.
std::string printable(std::string_view text);
// Bytes of `text` up to its first byte that is not valid UTF-8 (text.size() if none).
std::size_t utf8_valid_prefix(std::string_view text);

}  // namespace ewhflex
