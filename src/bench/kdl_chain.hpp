// SPDX-License-Identifier: MIT
// A robot file's chain as an Orocos KDL Chain: one segment per joint, whose tip is DH frame i
// and whose inertia (link i, the last with the payload) is expressed in that tip frame, then a
// fixed segment to the tool frame. Standard DH: the joint turns about (slides along) the z axis
// of the segment's root, frame i-1 (KDL's RotZ/TransZ), and the tip is M(i-1,i) at q = 0.
// Modified DH: the joint axis is the z axis of frame i itself, M(i-1,i)(0) · z through its
// origin (RotAxis/TransAxis). Tests: tests/bench/peers_agree_test.cpp.
#pragma once

#include <kdl/chain.hpp>

#include "model/robot.hpp"

namespace robomech::bench {

KDL::Chain make_kdl_chain(const Robot& robot);

}  // namespace robomech::bench
