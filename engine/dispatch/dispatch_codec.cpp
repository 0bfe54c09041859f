#include "dispatch_codec.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace ewhflex {
namespace {

// Every field of a DispatchResult in declaration order (dispatch_run.hpp): the one list that
// writing and reading both walk.
template <class Result, class Field>
void each_field(Result& r, Field&& field) {
    field(r.area);
    field(r.month);
    field(r.spec.direction);
    field(r.spec.start_min);
    field(r.spec.window_min);
    field(r.spec.horizon_min);
    field(r.spec.rebound_cap);
    field(r.measured_day);
    field(r.firm_mw);
    field(r.firm_lo_mw);
    field(r.firm_hi_mw);
    field(r.replica_firm_mw);
    field(r.replica_mean_mw);
    field(r.open_loop_mw);
    field(r.potential_mw);
    field(r.battery_mw);
    field(r.battery_refined_mw);
    field(r.rebound_peak_mw);
    field(r.rebound_energy_mwh);
    field(r.recovery_min);
    field(r.net_energy_mwh);
    field(r.stored_mwh_at_horizon);
    field(r.cold_share_base);
    field(r.cold_share_dispatch);
    field(r.candidate_passes);
    field(r.base_mw);
    field(r.dispatched_mw);
    field(r.delta_se_mw);
}

// A field's bytes: a number's (an enum's as its underlying integer), a list's length as 8
// bytes and then its doubles.
class Writer {
  public:
    explicit Writer(std::vector<std::byte>& out) : out_(out) {}
    template <typename T>
    void operator()(const T& v) {
        if constexpr (std::is_enum_v<T>) {
            (*this)(std::underlying_type_t<T>(v));
        } else {
            static_assert(std::is_arithmetic_v<T>);
            append(&v, sizeof(T));
        }
    }
    void operator()(const std::vector<double>& v) {
        (*this)(std::uint64_t(v.size()));
        append(v.data(), v.size() * sizeof(double));
    }

  private:
    void append(const void* data, std::size_t n) {
        const auto* p = static_cast<const std::byte*>(data);
        out_.insert(out_.end(), p, p + n);
    }
    std::vector<std::byte>& out_;
};

class Reader {
  public:
    Reader(std::span<const std::byte> bytes, std::size_t& at) : bytes_(bytes), at_(at) {}
    template <typename T>
    void operator()(T& v) {
        if constexpr (std::is_enum_v<T>) {
            std::underlying_type_t<T> u;
            (*this)(u);
            v = T(u);
        } else {
            static_assert(std::is_arithmetic_v<T>);
            std::memcpy(&v, take(sizeof(T)), sizeof(T));
        }
    }
    void operator()(std::vector<double>& v) {
        std::uint64_t n;
        (*this)(n);
        if (n > (bytes_.size() - at_) / sizeof(double)) truncated(n * sizeof(double));
        v.resize(n);
        std::memcpy(v.data(), take(n * sizeof(double)), n * sizeof(double));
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

// The area index travels as 8 bytes, as it always has.
static_assert(sizeof(std::size_t) == sizeof(std::uint64_t));

}  // namespace

void append_dispatch_result(const DispatchResult& r, std::vector<std::byte>& out) {
    each_field(r, Writer(out));
}

DispatchResult read_dispatch_result(std::span<const std::byte> bytes, std::size_t& at) {
    DispatchResult r;
    each_field(r, Reader(bytes, at));
    return r;
}

}  // namespace ewhflex
