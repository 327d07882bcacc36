// --shard K/N: the K-th of N contiguous slices of a list, so that N machines
// (or N jobs of any runner) together cover the list exactly once.
#pragma once

#include <cstddef>
#include <string_view>
#include <utility>

namespace shadelab {

struct Shard {
    std::size_t k = 1;  // 1-based, in [1, n]
    std::size_t n = 1;
};

// Parses "K/N" with 1 <= K <= N; throws std::invalid_argument with a message.
Shard parse_shard(std::string_view text);

// The half-open range [begin, end) of items shard `s` takes from `count`:
// begin = floor((k-1) count / n), end = floor(k count / n). The slices are
// contiguous, disjoint, cover every item, and differ in size by at most one.
std::pair<std::size_t, std::size_t> shard_range(std::size_t count, Shard s);

}  // namespace shadelab
