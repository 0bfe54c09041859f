#include "scenario_table.hpp"

namespace ewhflex {
namespace {

template <class T>
toml::array array_of(const std::vector<T>& values) {
    toml::array a;
    for (const T& v : values) a.push_back(v);
    return a;
}

toml::array pair_of(double lo, double hi) {
    return toml::array{lo, hi};
}

std::string absolute_path(const std::filesystem::path& p) {
    return std::filesystem::absolute(p).lexically_normal().string();
}

}  // namespace

toml::table scenario_table(const Scenario& s) {
    return toml::table{
        {"run", toml::table{{"seed", std::int64_t(s.seed)},
                            {"heaters", std::int64_t(s.heaters)},
                            {"t0min_profiles", std::int64_t(s.t0min_profiles)},
                            {"warmup_days", s.warmup_days},
                            {"measured_days", s.measured_days},
                            {"replicas", s.replicas},
                            {"months", array_of(s.months)},
                            {"areas", array_of(s.areas)}}},
        {"thermal", toml::table{{"desired_temp_c", s.desired_temp_c},
                                {"base_setpoint_c", s.base_setpoint_c},
                                {"max_temp_c", s.max_temp_c},
                                {"deadband_c", s.deadband_c}}},
        {"demand",
         toml::table{
             {"daily_volume_l", s.daily_volume_l},
             {"draw_duration_min", toml::array{s.draw_min_duration_min, s.draw_max_duration_min}},
             {"draw_flow_lpm", pair_of(s.draw_min_flow_lpm, s.draw_max_flow_lpm)}}},
        {"room", toml::table{{"cooled_share", s.cooled_share},
                             {"min_temp_c", pair_of(s.room_min_c.lo, s.room_min_c.hi)},
                             {"max_temp_c", pair_of(s.room_max_c.lo, s.room_max_c.hi)}}},
        {"flexibility", toml::table{{"windows_min", array_of(s.windows_min)},
                                    {"start_step_min", s.start_step_min}}},
        {"data", toml::table{{"classes", absolute_path(s.classes_csv)},
                             {"areas", absolute_path(s.areas_csv)},
                             {"ambient", absolute_path(s.ambient_csv)},
                             {"cold_water", absolute_path(s.cold_water_csv)},
                             {"hot_water_share", absolute_path(s.hot_water_share_csv)}}},
    };
}

}  // namespace ewhflex
