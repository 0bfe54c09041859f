#include "work_split.hpp"

#include <algorithm>

namespace ewhflex {

std::vector<Piece> rank_pieces(std::size_t types, long blocks, int rank, int ranks) {
    const long units = long(types) * blocks;
    // Units [first, last) of this rank: the first `units % ranks` ranks get one more.
    const long base = units / ranks, extra = units % ranks;
    const long first = rank * base + std::min<long>(rank, extra);
    const long last = first + base + (rank < extra ? 1 : 0);
    std::vector<Piece> pieces;
    for (long u = first; u < last;) {
        const long type = u / blocks, block = u % blocks;
        const long end = std::min(last - type * blocks, blocks);
        pieces.push_back({std::size_t(type), {block, end}});
        u = type * blocks + end;
    }
    return pieces;
}

}  // namespace ewhflex
