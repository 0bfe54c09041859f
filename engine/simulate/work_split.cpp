#include "work_split.hpp"

#include <algorithm>

namespace ewhflex {
namespace {

// Units [first, last) of `units` for this rank: the first `units % ranks` ranks get one more.
BlockRange share(long units, int rank, int ranks) {
    const long base = units / ranks, extra = units % ranks;
    const long first = rank * base + std::min<long>(rank, extra);
    return {first, first + base + (rank < extra ? 1 : 0)};
}

}  // namespace

std::vector<Piece> rank_pieces(std::size_t types, long blocks, int rank, int ranks) {
    const BlockRange mine = share(long(types) * blocks, rank, ranks);
    std::vector<Piece> pieces;
    for (long u = mine.first; u < mine.last;) {
        const long type = u / blocks, block = u % blocks;
        const long end = std::min(mine.last - type * blocks, blocks);
        pieces.push_back({std::size_t(type), {block, end}});
        u = type * blocks + end;
    }
    return pieces;
}

std::vector<Piece> rank_pieces_of_every_type(std::size_t types, long blocks, int rank, int ranks) {
    std::vector<Piece> pieces;
    for (std::size_t t = 0; t < types; ++t) pieces.push_back({t, share(blocks, rank, ranks)});
    return pieces;
}

}  // namespace ewhflex
