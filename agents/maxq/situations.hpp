// Planning situations drawn from a seed (for the benchmarks, the bench signature and the
// tests): both teams near their formation homes for a random ball, the ball at the feet of
// our field player nearest to it, everyone known, default player types.
#pragma once
#include <cstdint>
#include <vector>

#include "agents/maxq/maxq_play.hpp"

namespace agents::maxq {

/// `count` situations from `seed`, each with the search depth `depth`.
std::vector<PlannedSituation> sample_situations(std::uint64_t seed, int count, int depth,
                                                const sim::ServerParams& sp);

}  // namespace agents::maxq
