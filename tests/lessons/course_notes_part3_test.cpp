// SPDX-License-Identifier: MIT
// The notes' Part 3 formulas judged symbolically: every formula with two readings has them equal
// exactly where the table marks it right (so no slip hides behind the numbers), and each slip
// that remains shows as a non-zero symbolic difference in the entries it names. "W12 = L12·q̇2",
// read as Legnani writes it (L12: joint 2's screw, link 2 on link 1, in frame 0), is right.
#include <catch2/catch.hpp>
#include <map>

#include "io/robot_file.hpp"
#include "lesson/course_notes.hpp"

using namespace robomech;

namespace {

std::map<std::string, std::vector<std::string>> judge(
    const std::vector<CourseNotesFormula<Part3State>>& formulas) {
    std::map<std::string, std::vector<std::string>> differences;
    for (const auto& f : formulas) {
        CAPTURE(f.name);
        if (!f.symbolic) {
            CHECK_FALSE(f.printed_value);  // every evaluated formula is judged symbolically too
            continue;
        }
        differences[f.name] = compare_symbolically(f.symbolic());
        // Marked right exactly when its two readings are the same expression.
        CHECK(f.slip.empty() == differences[f.name].empty());
    }
    return differences;
}

bool names_entry(const std::vector<std::string>& differences, const std::string& entry) {
    for (const std::string& d : differences)
        if (d.rfind(entry, 0) == 0) return true;
    return false;
}

}  // namespace

TEST_CASE("Part 3 velocity formulas: the symbolic judgement agrees with the table") {
    const Robot robot = load_default_robot();
    const auto differences = judge(course_notes_part3_velocity(robot));
    REQUIRE(differences.size() == 6);
    SECTION("W12 = L12·q̇2 in Legnani's reading is W06 as the Jacobian gives it") {
        CHECK(differences.at("velocity matrix of the hand").empty());
        CHECK(differences.at("screw matrices in frame 0").empty());
        CHECK(differences.at("a screw seen from another frame").empty());
        CHECK(differences.at("velocity of the TCP").empty());
    }
    SECTION("the last column of W06 is not the velocity of O6: all three entries differ") {
        const auto& d = differences.at("velocity of the wrist centre O6");
        for (const char* entry : {"(1,1):", "(2,1):", "(3,1):"}) CHECK(names_entry(d, entry));
    }
    SECTION("W06 · P(6) is no position: its height misses the carriage's h") {
        const auto& d = differences.at("position of the TCP");
        REQUIRE(names_entry(d, "(3,1):"));
        CHECK(d.back().find("- h") != std::string::npos);
    }
}

TEST_CASE("Part 3 acceleration formulas: the symbolic judgement agrees with the table") {
    const Robot robot = load_default_robot();
    const auto differences = judge(course_notes_part3_acceleration(robot));
    REQUIRE(differences.size() == 4);
    // The printed recursion's middle term is L0i q̈i + (L0i q̇i)² for every joint.
    CHECK(differences.at("acceleration matrices").empty());
    CHECK(differences.at("angular acceleration of the hand").empty());
    CHECK(differences.at("acceleration of the TCP").empty());
    SECTION("H01 = M̈01 misses the turn back by M10: the rotation block differs") {
        const auto& d = differences.at("acceleration matrix of link 1");
        REQUIRE(d.size() == 4);
        for (const char* entry : {"(1,1):", "(1,2):", "(2,1):", "(2,2):"})
            CHECK(names_entry(d, entry));
    }
}
