// Which part of a run's simulations each rank does (docs/scale-out.md). Without events: the
// (type, heater block) units laid end to end, type after type, and cut into one contiguous,
// nearly equal range per rank, so ranks get whole types when types outnumber ranks and share
// a type's blocks otherwise. With events every type's blocks are cut over all the ranks, so
// that the types' event tallies can be summed into rank 0 one type at a time, in type order
// (run_simulations.cpp). The
// split depends only on the counts, and each block's tallies only on its own index, so the
// summed tallies are the same for any rank count.
#pragma once

#include <cstddef>
#include <vector>

#include "simulation.hpp"

namespace ewhflex {

struct Piece {
    std::size_t type;
    BlockRange blocks;
};

// The pieces of rank `rank` of `ranks`, at most one per type, in type order; empty when the
// rank has no unit (more ranks than units).
std::vector<Piece> rank_pieces(std::size_t types, long blocks, int rank, int ranks);

// One piece per type, in type order: the rank's share of that type's blocks (an empty range
// when there are more ranks than blocks).
std::vector<Piece> rank_pieces_of_every_type(std::size_t types, long blocks, int rank, int ranks);

}  // namespace ewhflex
