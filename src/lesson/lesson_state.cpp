// SPDX-License-Identifier: MIT
#include "lesson/lesson_state.hpp"

#include <fmt/format.h>

#include "io/course_units.hpp"
#include "io/joint_rates.hpp"
#include "lesson/course_notes.hpp"

namespace robomech {

void add_lesson_state_options(LessonCli& cli, LessonStateTexts& texts, bool with_accelerations) {
    cli.add_joint_values_option("--q", texts.q,
                                "Configuration (default: the worked example's Qin)");
    cli.app()
        .add_option("--qd", texts.qd,
                    "Joint velocities (one value per joint: °/s for revolute, m/s for prismatic; "
                    "default: the lesson's, inside every v_max)")
        ->expected(1, 50)
        ->allow_extra_args();
    if (with_accelerations)
        cli.app()
            .add_option("--qdd", texts.qdd,
                        "Joint accelerations (one value per joint: °/s² for revolute, m/s² for "
                        "prismatic; default: the lesson's, inside every a_max)")
            ->expected(1, 50)
            ->allow_extra_args();
    cli.app().add_option("--tiny", texts.tiny,
                         fmt::format("Below this |det J| the inverse becomes damped least squares "
                                     "(default {:g})",
                                     kDefaultTiny));
    cli.app().add_option("--damping", texts.damping,
                         fmt::format("Damping λ at det J = 0 (default {:g})", kDefaultMaxDamping));
}

LessonState parse_lesson_state(const Robot& robot, const LessonStateTexts& texts) {
    LessonState state;
    state.q = texts.q.empty() ? default_lesson_configuration(robot)
                              : parse_joint_values(robot, texts.q, "--q");
    state.qd_given = !texts.qd.empty();
    state.qd = state.qd_given ? parse_joint_rates(robot, texts.qd, "--qd", JointRate::Velocity)
                              : default_lesson_velocities(robot);
    state.qdd_given = !texts.qdd.empty();
    state.qdd = state.qdd_given
                    ? parse_joint_rates(robot, texts.qdd, "--qdd", JointRate::Acceleration)
                    : default_lesson_accelerations(robot);
    if (!texts.tiny.empty()) state.inverse.tiny = parse_positive_number(texts.tiny, "--tiny");
    if (!texts.damping.empty())
        state.inverse.max_damping = parse_positive_number(texts.damping, "--damping");
    return state;
}

}  // namespace robomech
