// The one exception type for bad input: it names the file, the line (and column where it
// applies), the offending value and what was expected. The command line maps it to exit 2;
// the Python module raises it as ewhflex.InputError with the same parts.
#pragma once

#include <stdexcept>
#include <string>

namespace ewhflex {

class InputError : public std::runtime_error {
  public:
    // line and column are 1-based; 0 means "not applicable".
    InputError(const std::string& file, int line, int column, const std::string& message)
        : std::runtime_error(format(file, line, column, message)),
          file_(file),
          line_(line),
          column_(column),
          message_(message) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int column() const { return column_; }
    const std::string& message() const { return message_; }  // without the file:line: prefix

  private:
    static std::string format(const std::string& file, int line, int column,
                              const std::string& message);
    std::string file_;
    int line_, column_;
    std::string message_;
};

}  // namespace ewhflex
