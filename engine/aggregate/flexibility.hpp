// Sliding-window flexibility of docs/model.md §10 on an area's summed profiles.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

namespace ewhflex {

struct FlexPoint {
    int window_min;
    int start_min;
    double flex_mw;     // max(0, raw_min_mw)
    double energy_mwh;  // integral of the margin over the window (MWh), Sec. II.B's energy view
    double raw_min_mw;  // min over t = start .. start + window - 1 (mod 1440) of the margin
    // raw_min_mw corrected for the bias of a window minimum, and its 95 % interval from the
    // replicas (NaN with one replica), which is centred on it (docs/model.md §16); the flex_
    // values are the same clipped at zero, so flex_lo <= flex_corrected <= flex_hi.
    double raw_corrected_mw = 0.0;
    double raw_lo_mw = 0.0;
    double raw_hi_mw = 0.0;
    double flex_corrected_mw() const { return clip(raw_corrected_mw); }
    double flex_lo_mw() const { return clip(raw_lo_mw); }
    double flex_hi_mw() const { return clip(raw_hi_mw); }

  private:
    // NaN (no interval) stays NaN: std::max(0, NaN) would print a misleading 0.
    static double clip(double v) { return std::isnan(v) ? v : std::max(0.0, v); }
};

// margin_mw[t] is P^max - P^b (upward) or P^b - P^min (downward), t = 0..1439; the typical
// day is periodic, so windows that pass midnight wrap. Points are ordered by window, then start.
std::vector<FlexPoint> window_flexibility(std::span<const double> margin_mw,
                                          std::span<const int> windows_min, int start_step_min);

}  // namespace ewhflex
