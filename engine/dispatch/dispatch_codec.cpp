#include "dispatch_codec.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace ewhflex {
namespace {

class Writer {
  public:
    explicit Writer(std::vector<std::byte>& out) : out_(out) {}
    template <typename T>
    void value(const T& v) {
        static_assert(std::is_arithmetic_v<T>);
        const auto* p = reinterpret_cast<const std::byte*>(&v);
        out_.insert(out_.end(), p, p + sizeof(T));
    }
    void values(const std::vector<double>& v) {
        value(std::uint64_t(v.size()));
        const auto* p = reinterpret_cast<const std::byte*>(v.data());
        out_.insert(out_.end(), p, p + v.size() * sizeof(double));
    }

  private:
    std::vector<std::byte>& out_;
};

class Reader {
  public:
    Reader(std::span<const std::byte> bytes, std::size_t& at) : bytes_(bytes), at_(at) {}
    template <typename T>
    T value() {
        static_assert(std::is_arithmetic_v<T>);
        T v;
        std::memcpy(&v, take(sizeof(T)), sizeof(T));
        return v;
    }
    std::vector<double> values() {
        const auto n = value<std::uint64_t>();
        if (n > (bytes_.size() - at_) / sizeof(double)) truncated(n * sizeof(double));
        std::vector<double> v(n);
        std::memcpy(v.data(), take(n * sizeof(double)), n * sizeof(double));
        return v;
    }

  private:
    const std::byte* take(std::size_t n) {
        if (n > bytes_.size() - at_) truncated(n);
        const std::byte* p = bytes_.data() + at_;
        at_ += n;
        return p;
    }
    [[noreturn]] void truncated(std::size_t n) const {
        throw std::runtime_error("dispatch result bytes: " + std::to_string(n) +
                                 " bytes needed at offset " + std::to_string(at_) + " of " +
                                 std::to_string(bytes_.size()));
    }
    std::span<const std::byte> bytes_;
    std::size_t& at_;
};

}  // namespace

// The fields in declaration order (dispatch_run.hpp); read_dispatch_result reads them back in
// the same order.
void append_dispatch_result(const DispatchResult& r, std::vector<std::byte>& out) {
    Writer w(out);
    w.value(std::uint64_t(r.area));
    w.value(r.month);
    w.value(int(r.spec.direction));
    w.value(r.spec.start_min);
    w.value(r.spec.window_min);
    w.value(r.spec.horizon_min);
    w.value(r.spec.rebound_cap);
    w.value(r.measured_day);
    w.value(r.firm_mw);
    w.value(r.firm_lo_mw);
    w.value(r.firm_hi_mw);
    w.values(r.replica_firm_mw);
    w.value(r.replica_mean_mw);
    w.value(r.open_loop_mw);
    w.value(r.potential_mw);
    w.value(r.battery_mw);
    w.value(r.battery_refined_mw);
    w.value(r.rebound_peak_mw);
    w.value(r.rebound_energy_mwh);
    w.value(r.recovery_min);
    w.value(r.net_energy_mwh);
    w.value(r.stored_mwh_at_horizon);
    w.value(r.cold_share_base);
    w.value(r.cold_share_dispatch);
    w.value(r.candidate_passes);
    w.values(r.base_mw);
    w.values(r.dispatched_mw);
    w.values(r.delta_se_mw);
}

DispatchResult read_dispatch_result(std::span<const std::byte> bytes, std::size_t& at) {
    Reader in(bytes, at);
    DispatchResult r;
    r.area = std::size_t(in.value<std::uint64_t>());
    r.month = in.value<int>();
    r.spec.direction = Direction(in.value<int>());
    r.spec.start_min = in.value<int>();
    r.spec.window_min = in.value<int>();
    r.spec.horizon_min = in.value<int>();
    r.spec.rebound_cap = in.value<double>();
    r.measured_day = in.value<int>();
    r.firm_mw = in.value<double>();
    r.firm_lo_mw = in.value<double>();
    r.firm_hi_mw = in.value<double>();
    r.replica_firm_mw = in.values();
    r.replica_mean_mw = in.value<double>();
    r.open_loop_mw = in.value<double>();
    r.potential_mw = in.value<double>();
    r.battery_mw = in.value<double>();
    r.battery_refined_mw = in.value<double>();
    r.rebound_peak_mw = in.value<double>();
    r.rebound_energy_mwh = in.value<double>();
    r.recovery_min = in.value<int>();
    r.net_energy_mwh = in.value<double>();
    r.stored_mwh_at_horizon = in.value<double>();
    r.cold_share_base = in.value<double>();
    r.cold_share_dispatch = in.value<double>();
    r.candidate_passes = in.value<int>();
    r.base_mw = in.values();
    r.dispatched_mw = in.values();
    r.delta_se_mw = in.values();
    return r;
}

}  // namespace ewhflex
