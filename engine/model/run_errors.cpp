#include "run_errors.hpp"

#include <new>

#include "cluster.hpp"
#include "input_error.hpp"
#include "memory_estimate.hpp"

namespace ewhflex {

ErrorReport report_of(const std::exception_ptr& error) {
    try {
        std::rethrow_exception(error);
    } catch (const RankFailure& e) {
        return {e.exit_code(), e.message()};
    } catch (const InputError& e) {
        return {EXIT_BAD_INPUT, std::string("error: ") + e.what()};
    } catch (const std::invalid_argument& e) {  // e.g. an unknown or unavailable --arch
        return {EXIT_BAD_INPUT, std::string("error: ") + e.what()};
    } catch (const std::bad_alloc&) {
        return {EXIT_BAD_INPUT, "error: " + out_of_memory_message()};
    } catch (const std::exception& e) {
        return {EXIT_INTERNAL, std::string("internal error: ") + e.what()};
    } catch (...) {
        return {EXIT_INTERNAL, "internal error: an exception of unknown type"};
    }
}

void run_checked_on_every_rank(const std::function<void()>& checks) {
    if (cluster::size() == 1) {
        checks();
        return;
    }
    std::exception_ptr error;
    try {
        checks();
    } catch (...) {
        error = std::current_exception();
    }
    const ErrorReport mine = error ? report_of(error) : ErrorReport{0, {}};
    const int code = cluster::max_over_ranks(mine.exit_code);
    if (code == 0) return;
    const bool root_failed = cluster::max_over_ranks(cluster::is_root() && error) != 0;
    const bool reports = error && (cluster::is_root() || !root_failed);
    throw RankFailure(code, reports ? mine.message : std::string());
}

}  // namespace ewhflex
