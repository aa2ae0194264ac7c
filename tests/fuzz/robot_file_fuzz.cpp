// SPDX-License-Identifier: MIT
// Fuzzes the robot-file loader from text: any input must either load or be refused with
// robomech::InputError. Any other exception, a crash, a sanitizer report, a leak or a hang is a
// bug. Relative mesh paths resolve against the source tree's robots/, so the seed corpus (the
// robots/ files) loads completely and mutations reach every field.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/robot_file.hpp"
#include "math/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const robomech::Robot robot =
            robomech::load_robot_from_text(text, "<fuzz>", ROBOMECH_SOURCE_DIR "/robots");
        // A loaded robot keeps the promises the rest of the library relies on.
        if (robot.dof() < 1 || robot.dof() > robomech::kMaxJoints) __builtin_trap();
        if (robot.links.size() != robot.joints.size()) __builtin_trap();
        for (const robomech::Joint& joint : robot.joints)
            if (!(joint.limits.q_min <= joint.limits.q_max) || !(joint.limits.v_max > 0.0))
                __builtin_trap();
    } catch (const robomech::InputError&) {
        // refused with a message: what bad input must get
    }
    return 0;
}
