// load_inputs on the built-in scenario (Tables I and II, the data tables) and on broken CSV
// files: every failure is an InputError naming the file and, where a row is at fault, its line.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <sstream>
#include <string>

#include "data_table.hpp"
#include "inputs.hpp"
#include "run_table.hpp"
#include "scenario.hpp"
#include "test_support.hpp"

namespace ewhflex {
namespace {

using test::expect_input_error;
using test::TempDir;

TEST(Inputs, TableIClassesAndShellResistance) {
    const Inputs& in = test::paper_inputs();
    ASSERT_EQ(in.classes.size(), 3u);
    const char* names[] = {"50l", "80l", "100l"};
    const double capacity[] = {50, 80, 100};
    const double power_w[] = {1200, 1200, 1500};
    const double r[] = {1.0909, 0.8000, 0.6923};  // docs/model.md §1
    const double diffusion[] = {22, 60, 18};
    for (int c = 0; c < 3; ++c) {
        SCOPED_TRACE(names[c]);
        EXPECT_EQ(in.classes[c].name, names[c]);
        EXPECT_DOUBLE_EQ(in.classes[c].capacity_l, capacity[c]);
        EXPECT_DOUBLE_EQ(in.classes[c].power_w, power_w[c]);
        EXPECT_NEAR(in.classes[c].shell_resistance_c_per_w, r[c], 1e-4);
        EXPECT_DOUBLE_EQ(in.classes[c].diffusion_percent, diffusion[c]);
    }
}

TEST(Inputs, TableIIAreasAndZones) {
    const Inputs& in = test::paper_inputs();
    EXPECT_EQ(in.zones, (std::vector<std::string>{"B", "C", "D", "E", "F"}));
    const Area& sicily = in.area("Sicily");
    EXPECT_DOUBLE_EQ(sicily.installed_mw, 934.76);
    EXPECT_EQ(sicily.zone_percent, (std::vector<double>{85, 6, 5, 3, 0}));
    const Area& italy = in.area("Italy");
    EXPECT_DOUBLE_EQ(italy.installed_mw, 4508.87);
    EXPECT_EQ(italy.zone_percent, (std::vector<double>{19.3, 29.2, 26.1, 24.4, 0.9}));
    EXPECT_THROW(in.area("Atlantis"), std::out_of_range);
}

TEST(Inputs, AmbientColdWaterAndHotWaterTables) {
    const Inputs& in = test::paper_inputs();
    for (const std::string& z : in.zones) {
        ASSERT_TRUE(in.ambient_c.contains(z)) << "zone " << z;
        for (const HourlyProfile& month : in.ambient_c.at(z))
            for (double t : month) EXPECT_TRUE(t > -60.0 && t < 60.0);
    }
    EXPECT_DOUBLE_EQ(in.ambient_c.at("B")[0][0], 7.85);  // first data row of the file
    EXPECT_DOUBLE_EQ(in.cold_water_c[1], 13.64);         // February
    EXPECT_DOUBLE_EQ(in.cold_water_c[7], 22.89);         // August
    // Renormalised to 100: exactly up to the rounding of 24 additions.
    const double sum =
        std::accumulate(in.hot_water_share_percent.begin(), in.hot_water_share_percent.end(), 0.0);
    EXPECT_NEAR(sum, 100.0, 24 * 100.0 * 0x1p-52);
    for (int h = 1; h <= 4; ++h) EXPECT_EQ(in.hot_water_share_percent[h], 0.0) << "hour " << h;
    for (double share : in.hot_water_share_percent) EXPECT_GE(share, 0.0);
    // Every table read has its checksum recorded.
    ASSERT_EQ(in.checksums.size(), 5u);
    for (const auto& c : in.checksums) {
        EXPECT_EQ(c.sha256.size(), 64u) << c.role;
        EXPECT_EQ(c.sha256.find_first_not_of("0123456789abcdef"), std::string::npos) << c.role;
    }
}

// ---- broken tables ------------------------------------------------------------------------

std::string cold_water_csv(int skip_month = 0, const std::string& bad_row = {}) {
    std::ostringstream s;
    s << "# test table\nmonth,cold_water_c\n";
    for (int m = 1; m <= 12; ++m) {
        if (m == skip_month) continue;
        if (m == 4 && !bad_row.empty())
            s << bad_row << "\n";
        else
            s << m << "," << 10.0 + m << "\n";
    }
    return s.str();
}

// Line of hour h in hot_water_csv: one comment, the header, then hours from 0.
int hot_water_line(int h) {
    return 3 + h;
}

std::string hot_water_csv(double scale = 1.0, int duplicate_hour = -1,
                          const std::string& bad_share = {}) {
    std::ostringstream s;
    s << "# test table\nhour,share_percent\n";
    for (int h = 0; h < 24; ++h) {
        if (h == 7 && !bad_share.empty())
            s << h << "," << bad_share << "\n";
        else
            s << h << "," << (h == 23 ? 8.0 : 4.0) * scale << "\n";  // sums to 100 * scale
        if (h == duplicate_hour) s << h << ",0\n";
    }
    return s.str();
}

TEST(InputsErrors, MissingColumn) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    s.data().classes_csv =
        dir.write("classes.csv",
                  "class,model,capacity_l,power_kw,standing_loss_kwh_per_day,loss_test_water_c,"
                  "loss_test_ambient_c\n"
                  "80l,X,80,1.2,1.35,65,20\n");
    expect_input_error([&] { load_inputs(s); },
                       {s.data().classes_csv.string() + ":1", "header", "diffusion_percent"});
}

TEST(InputsErrors, RowWithTooFewCells) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    s.data().cold_water_csv = dir.write("cold.csv", cold_water_csv(0, "4"));
    expect_input_error([&] { load_inputs(s); }, {s.data().cold_water_csv.string() + ":6", "cells"});
}

TEST(InputsErrors, NonNumericCellNamesLineAndColumn) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    s.data().cold_water_csv = dir.write("cold.csv", cold_water_csv(0, "4,warm"));
    // Line 6 (comment, header, months 1..3), column 2.
    expect_input_error(
        [&] { load_inputs(s); },
        {s.data().cold_water_csv.string() + ":6:2:", "'warm'", "cold_water_c", "not a number"});
}

// A value just beyond either end of a column's range is refused, one at the end accepted
// (cold water: 0 to 60 degC).
TEST(InputsErrors, ValuesAtAndBeyondAColumnsRange) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    for (const char* bad : {"4,60.001", "4,-0.001"}) {
        s.data().cold_water_csv = dir.write("cold.csv", cold_water_csv(0, bad));
        expect_input_error([&] { load_inputs(s); },
                           {s.data().cold_water_csv.string() + ":6:2:", "out of range", "0 to 60"});
    }
    for (const char* good : {"4,60", "4,0"}) {
        s.data().cold_water_csv = dir.write("cold.csv", cold_water_csv(0, good));
        EXPECT_NO_THROW(load_inputs(s)) << good;
    }
}

// A whole-number column takes whole numbers only, not their leading digits ("4.5", "4x"); and
// '#' starts a comment only above the header: below it the line is a row, refused as such.
TEST(InputsErrors, WholeNumbersWholeAndCommentsOnlyAboveTheHeader) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    for (const char* bad : {"4.5,14", "4x,14", "#4,14"}) {
        s.data().cold_water_csv = dir.write("cold.csv", cold_water_csv(0, bad));
        expect_input_error(
            [&] { load_inputs(s); },
            {s.data().cold_water_csv.string() + ":6:1:", "month", "not a whole number"});
    }
}

TEST(InputsErrors, NaNIsRejected) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    s.data().hot_water_share_csv = dir.write("hot.csv", hot_water_csv(1.0, -1, "nan"));
    expect_input_error([&] { load_inputs(s); }, {s.data().hot_water_share_csv.string() + ":" +
                                                     std::to_string(hot_water_line(7)) + ":2:",
                                                 "nan", "finite"});
}

TEST(InputsErrors, DuplicateHour) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    s.data().hot_water_share_csv = dir.write("hot.csv", hot_water_csv(1.0, 5));
    // The duplicate follows hour 5's row; hour 5 itself is on line hot_water_line(5).
    const int dup_line = hot_water_line(5) + 1;
    expect_input_error(
        [&] { load_inputs(s); },
        {s.data().hot_water_share_csv.string() + ":" + std::to_string(dup_line),
         "hour 5 appears twice", "first on line " + std::to_string(hot_water_line(5))});
}

TEST(InputsErrors, DuplicateAmbientHour) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    std::ostringstream t;
    t << "zone,month,hour,temp_c\n";
    for (const char* z : {"B", "C", "D", "E", "F"})
        for (int m = 1; m <= 12; ++m)
            for (int h = 0; h < 24; ++h) t << z << "," << m << "," << h << ",15\n";
    t << "C,3,7,16\n";  // line 2 + 5*288 = 1442
    s.data().ambient_csv = dir.write("ambient.csv", t.str());
    expect_input_error([&] { load_inputs(s); }, {s.data().ambient_csv.string() + ":1442",
                                                 "appears twice", "month 3", "hour 7"});
}

TEST(InputsErrors, MissingMonth) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    s.data().cold_water_csv = dir.write("cold.csv", cold_water_csv(7));
    expect_input_error([&] { load_inputs(s); }, {s.data().cold_water_csv.string(), "month 7"});
}

TEST(InputsErrors, MonthOutOfRange) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    s.data().cold_water_csv = dir.write("cold.csv", cold_water_csv(0, "13,15"));
    expect_input_error([&] { load_inputs(s); },
                       {s.data().cold_water_csv.string() + ":6:1:", "13", "out of range"});
}

TEST(InputsErrors, SharesNotSummingTo100) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    s.data().hot_water_share_csv = dir.write("hot.csv", hot_water_csv(0.9));
    expect_input_error([&] { load_inputs(s); },
                       {s.data().hot_water_share_csv.string(), "sum to 89.99999999999999", "100"});
}

TEST(InputsErrors, MissingFile) {
    Scenario s = test::paper_scenario();
    s.data().areas_csv = "/nonexistent/ewhflex/areas.csv";
    expect_input_error([&] { load_inputs(s); }, {"/nonexistent/ewhflex/areas.csv", "not found"});
}

TEST(InputsErrors, UnknownAreaSuggestsTheNearestName) {
    Scenario s = test::paper_scenario();
    s.run().areas = {"Sicliy"};
    expect_input_error([&] { load_inputs(s); }, {"Sicliy", "did you mean 'Sicily'"});
}

TEST(Inputs, ByteOrderMarkAndCrLfAreAccepted) {
    TempDir dir;
    Scenario s = test::paper_scenario();
    std::string cold = "\xEF\xBB\xBF" + cold_water_csv();
    std::string crlf;
    for (char c : cold) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    s.data().cold_water_csv = dir.write("cold.csv", crlf);
    std::string hot;
    for (char c : "\xEF\xBB\xBF" + hot_water_csv())
        hot += c == '\n' ? std::string("\r\n") : std::string(1, c);
    s.data().hot_water_share_csv = dir.write("hot.csv", hot);
    Inputs in;
    ASSERT_NO_THROW(in = load_inputs(s));
    for (int m = 1; m <= 12; ++m) EXPECT_DOUBLE_EQ(in.cold_water_c[m - 1], 10.0 + m);
    EXPECT_DOUBLE_EQ(in.hot_water_share_percent[0], 4.0);
    EXPECT_DOUBLE_EQ(in.hot_water_share_percent[23], 8.0);
}

}  // namespace
}  // namespace ewhflex
