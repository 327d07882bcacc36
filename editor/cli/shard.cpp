#include "editor/cli/shard.h"

#include <charconv>
#include <stdexcept>
#include <string>

namespace shadelab {

Shard parse_shard(std::string_view text) {
    const std::string shown = "--shard " + std::string(text);
    const std::size_t slash = text.find('/');
    if (slash == std::string_view::npos) throw std::invalid_argument(shown + ": expected K/N, e.g. 2/8");
    auto number = [&](std::string_view digits) {
        std::size_t value = 0;
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (digits.empty() || error != std::errc() || end != digits.data() + digits.size())
            throw std::invalid_argument(shown + ": expected K/N with whole numbers, e.g. 2/8");
        return value;
    };
    Shard s{number(text.substr(0, slash)), number(text.substr(slash + 1))};
    if (s.n < 1 || s.n > 1000000) throw std::invalid_argument(shown + ": N must be in [1, 1000000]");
    if (s.k < 1 || s.k > s.n) throw std::invalid_argument(shown + ": K must be in [1, N] (shards count from 1)");
    return s;
}

std::pair<std::size_t, std::size_t> shard_range(std::size_t count, Shard s) {
    // 128-bit-free: count * k fits easily for any list that fits in memory.
    return {(s.k - 1) * count / s.n, s.k * count / s.n};
}

}  // namespace shadelab
