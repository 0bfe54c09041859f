// A scenario written back as TOML: every parameter of the schema with its resolved value and
// data paths made absolute, so the text means the same scenario from any folder.
#pragma once

#include <toml++/toml.h>

#include "scenario.hpp"

namespace ewhflex {

toml::table scenario_table(const Scenario& s);

}  // namespace ewhflex
