#include "sweep_schedule.hpp"

#include <chrono>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>

#include "cancel.hpp"
#include "cluster.hpp"

namespace ewhflex {
namespace {

// A rank's request carries the case it has just finished (or NO_CASE at first); the answer is
// the next case, or NO_CASE: nothing is left and the rank is done.
constexpr std::int64_t NO_CASE = -1;

void ask_for_cases(const CaseWork& work) {
    std::int64_t finished = NO_CASE;
    for (;;) {
        cluster::send(0, finished);
        const std::int64_t next = cluster::receive_from(0);
        if (next == NO_CASE) return;
        work.run(int(next));
        finished = next;
    }
}

bool stopped(const CaseWork& work) {
    return work.stop && work.stop->load(std::memory_order_relaxed);
}

// Rank 0: a thread of its own runs cases; this thread hands out the others and reports every
// finished case. Requests are polled (with a short sleep) rather than waited for, because MPI
// implementations spin while they wait and would take a core from the cases.
void hand_out_cases(const CaseWork& work) {
    std::mutex mutex;
    int next = 0;
    std::vector<int> finished_here;
    bool here_over = false;
    std::exception_ptr error;
    const auto take = [&]() -> std::int64_t {
        std::lock_guard lock(mutex);
        while (next < work.cases && !stopped(work))
            if (const int c = next++; work.to_run(c)) return c;
        return NO_CASE;
    };
    std::thread here([&] {
        try {
            for (std::int64_t c = take(); c != NO_CASE; c = take()) {
                work.run(int(c));
                std::lock_guard lock(mutex);
                finished_here.push_back(int(c));
            }
        } catch (...) {
            std::lock_guard lock(mutex);
            error = std::current_exception();
        }
        std::lock_guard lock(mutex);
        here_over = true;
    });
    int asking = cluster::size() - 1;  // ranks not yet told that nothing is left
    for (;;) {
        std::vector<int> reports;
        bool over = false;
        {
            std::lock_guard lock(mutex);
            reports.swap(finished_here);
            over = here_over;
        }
        for (int c : reports) work.on_done(c, 0);
        if (over && (error || stopped(work) || asking == 0)) break;
        if (asking > 0 && !stopped(work))
            if (const auto request = cluster::poll_from_any()) {
                if (request->value != NO_CASE) work.on_done(int(request->value), request->from);
                const std::int64_t c = take();
                cluster::send(request->from, c);
                if (c == NO_CASE) --asking;
                continue;
            }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    here.join();
    if (error) std::rethrow_exception(error);
    if (stopped(work)) throw Cancelled();
}

}  // namespace

void run_cases(const CaseWork& work) {
    if (cluster::size() == 1) {
        for (int c = 0; c < work.cases; ++c) {
            throw_if_cancelled(work.stop);
            if (!work.to_run(c)) continue;
            work.run(c);
            work.on_done(c, 0);
        }
        return;
    }
    if (cluster::is_root())
        hand_out_cases(work);
    else
        ask_for_cases(work);
}

}  // namespace ewhflex
