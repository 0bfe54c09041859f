// The sweep's case schedule in a single process (engine/sweep/sweep_schedule.hpp): the cases still
// to run run in order, each asked about once when its turn comes and reported once as finished
// by rank 0, and a stop ends the schedule between cases with Cancelled. Under mpirun it is tested
// by tests/cli/mpi_sweep.sh.
#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "cancel.hpp"
#include "sweep_schedule.hpp"

namespace ewhflex {
namespace {

TEST(SweepSchedule, OneProcessRunsTheCasesStillToRunInOrderAndReportsEach) {
    std::vector<int> asked, ran, reported;
    CaseWork work;
    work.cases = 5;
    work.to_run = [&](int c) {
        asked.push_back(c);
        return c != 1 && c != 3;  // finished by an earlier run
    };
    work.run = [&](int c) {
        EXPECT_EQ(asked.back(), c);  // asked when its turn comes, not all up front
        ran.push_back(c);
    };
    work.on_done = [&](int c, int rank) {
        EXPECT_EQ(rank, 0);
        reported.push_back(c);
    };
    run_cases(work);
    EXPECT_EQ(asked, (std::vector<int>{0, 1, 2, 3, 4}));
    EXPECT_EQ(ran, (std::vector<int>{0, 2, 4}));
    EXPECT_EQ(reported, ran);
}

TEST(SweepSchedule, AStopEndsTheScheduleBetweenCases) {
    std::atomic<bool> stop{false};
    std::vector<int> ran;
    CaseWork work;
    work.run = [&](int c) {
        ran.push_back(c);
        stop = true;  // e.g. SIGTERM while the first case runs
    };
    work.cases = 3;
    work.to_run = [](int) { return true; };
    work.on_done = [](int, int) {};
    work.stop = &stop;
    EXPECT_THROW(run_cases(work), Cancelled);
    EXPECT_EQ(ran, (std::vector<int>{0}));
}

}  // namespace
}  // namespace ewhflex
