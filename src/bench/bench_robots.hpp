// SPDX-License-Identifier: MIT
// The robots and joint states the benchmark times: the course robot, and random revolute chains
// of n joints with moderate masses and lengths (so M stays well conditioned and the engines'
// q̈ can be compared to 1e-9 even at n = 48). Seeded: every run times the same work.
#pragma once

#include <cstdint>
#include <vector>

#include "bench/engine.hpp"
#include "model/robot.hpp"

namespace robomech::bench {

Robot make_random_revolute_chain(int n, std::uint64_t seed);

// `count` states inside the joint ranges; φ = robomech's inverse dynamics at (q, q̇, q̈), so
// forward dynamics has a known answer; t inside a synchronised plan; M_0_t = FK(q) for IK.
std::vector<BenchState> make_state_pool(const Robot& robot, int count, std::uint64_t seed);

}  // namespace robomech::bench
