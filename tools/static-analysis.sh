#!/usr/bin/env bash
# cppcheck on the engine and the kernels: warnings, performance and portability checks; any
# finding fails. Third-party headers are not analysed (only their names are resolved).
set -euo pipefail
cd "$(dirname "$0")/.."
cppcheck --quiet --error-exitcode=1 --std=c++20 --language=c++ \
    --enable=warning,performance,portability --inline-suppr \
    --suppress=missingIncludeSystem --suppress=unknownMacro \
    $(printf -- "-I %s " engine/*/) -I kernels -DEWHFLEX_VERSION='"0"' \
    engine kernels
echo "cppcheck: engine/ and kernels/ clean"
