#include "input_error.hpp"

#include <sstream>

namespace ewhflex {

std::string InputError::format(const std::string& file, int line, int column,
                               const std::string& message) {
    std::ostringstream where;
    where << file;
    if (line > 0) where << ':' << line;
    if (line > 0 && column > 0) where << ':' << column;
    if (!file.empty()) where << ": ";
    where << message;
    return where.str();
}

}  // namespace ewhflex
