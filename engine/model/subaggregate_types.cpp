#include "subaggregate_types.hpp"

#include <algorithm>

#include "random_streams.hpp"
#include "run_table.hpp"

namespace ewhflex {

std::vector<SubaggregateType> subaggregate_types(const RunTable& run, const Inputs& in) {
    std::vector<SubaggregateType> types;
    for (std::size_t z = 0; z < in.zones.size(); ++z) {
        const bool used =
            std::any_of(run.areas.begin(), run.areas.end(),
                        [&](const std::string& a) { return in.area(a).zone_percent[z] > 0.0; });
        if (!used) continue;
        for (std::size_t c = 0; c < in.classes.size(); ++c)
            if (in.classes[c].diffusion_percent > 0.0)
                types.push_back({z, c, subaggregate_type_id(in.zones[z], in.classes[c].name)});
    }
    return types;
}

Eigen::MatrixXd nominal_powers_mw(const RunTable& run, const Inputs& in,
                                  const std::vector<SubaggregateType>& types) {
    Eigen::MatrixXd nominal =
        Eigen::MatrixXd::Zero(Eigen::Index(run.areas.size()), Eigen::Index(types.size()));
    for (std::size_t a = 0; a < run.areas.size(); ++a) {
        const Area& area = in.area(run.areas[a]);
        for (std::size_t t = 0; t < types.size(); ++t)
            nominal(Eigen::Index(a), Eigen::Index(t)) =
                area.installed_mw * area.zone_percent[types[t].zone] / 100.0 *
                in.classes[types[t].ewh_class].diffusion_percent / 100.0;
    }
    return nominal;
}

}  // namespace ewhflex
