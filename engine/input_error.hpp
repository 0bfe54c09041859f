// The one exception type for bad input: it names the file, the line (and column where it
// applies), the offending value and what was expected. The command line maps it to exit 2.
#pragma once

#include <stdexcept>
#include <string>

namespace ewhflex {

class InputError : public std::runtime_error {
  public:
    // line and column are 1-based; 0 means "not applicable".
    InputError(const std::string& file, int line, int column, const std::string& message)
        : std::runtime_error(format(file, line, column, message)) {}

  private:
    static std::string format(const std::string& file, int line, int column,
                              const std::string& message);
};

}  // namespace ewhflex
