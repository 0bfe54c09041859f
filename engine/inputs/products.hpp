// Market products a fleet may qualify for (docs/model.md §21): a product file (TOML) names the
// fleet direction(s), the hold, the starts it must be offered at, the minimum size, the
// confidence, the full activation time and an optional rebound cap. The presets shipped in
// data/products/ are examples with their source and year, for users to edit.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "activation.hpp"

namespace ewhflex {

struct Scenario;

struct Product {
    std::string name;                   // the file's stem: the products.csv key
    std::string title;                  // one line for people
    std::string market_direction;       // as the market names it, from the grid's side
    std::vector<Direction> directions;  // the fleet's (up = more consumption)
    int window_min = 60;
    std::vector<int> starts;  // minutes of the day, ascending
    double min_mw = 1.0;
    double confidence = 0.95;  // the firm MW's lower bound is taken at this level
    double full_activation_min = 15.0;
    double rebound_cap = -1.0;  // -1: free release
    std::filesystem::path file;

    // Whether a 1-minute step can resolve the product's full activation time.
    bool resolvable() const { return full_activation_min >= 1.0; }
};

// Reads and checks a product file; throws InputError naming the file, line and key.
Product load_product(const std::filesystem::path& file);

// The products the scenario names (dispatch.products): a bare name is the preset
// DATA/products/NAME.toml, anything else a file relative to the scenario's folder.
std::vector<Product> scenario_products(const Scenario& s);

}  // namespace ewhflex
