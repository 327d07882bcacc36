#include "editor/cli/shard.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace shadelab {
namespace {

TEST(Shard, SlicesPartitionEveryListExactly) {
    for (std::size_t count = 0; count <= 40; ++count)
        for (std::size_t n = 1; n <= 12; ++n) {
            std::size_t next = 0;
            for (std::size_t k = 1; k <= n; ++k) {
                const auto [begin, end] = shard_range(count, {k, n});
                EXPECT_EQ(begin, next) << count << " " << k << "/" << n;  // contiguous, no gap, no overlap
                EXPECT_LE(end - begin, count / n + 1);
                EXPECT_GE(end - begin, count / n);
                next = end;
            }
            EXPECT_EQ(next, count);
        }
}

TEST(Shard, Parses) {
    const Shard s = parse_shard("2/8");
    EXPECT_EQ(s.k, 2u);
    EXPECT_EQ(s.n, 8u);
    for (const char* bad : {"0/4", "5/4", "1/0", "1", "a/b", "1/2/3", "-1/4", "/4", "1/"})
        EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace shadelab
