// SPDX-License-Identifier: MIT
// What the robot-file tests share: a temporary folder, the smallest valid robot file with its
// line numbers (a test changes one line and knows the line the message must name), and a
// helper that returns the InputError message of loading a text.
#pragma once

#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "io/robot_file.hpp"
#include "math/input_error.hpp"

namespace robomech::test {

// A fresh folder under the system's temporary folder, removed with its contents at the end.
class TempFolder {
public:
    TempFolder() {
        static std::atomic<int> counter{0};
        std::random_device random;
        path_ = std::filesystem::temp_directory_path() /
                ("robomech_io_test_" + std::to_string(::getpid()) + "_" +
                 std::to_string(counter++) + "_" + std::to_string(random()));
        std::filesystem::create_directories(path_);
    }
    ~TempFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;

    const std::filesystem::path& path() const { return path_; }

    // Writes `text` to `name` inside the folder (creating sub-folders) and returns its path.
    std::string write(const std::string& name, const std::string& text) const {
        const std::filesystem::path file = path_ / name;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream out(file, std::ios::binary);
        out << text;
        return file.string();
    }

private:
    std::filesystem::path path_;
};

// Line numbers (1-based) of minimal_robot_lines().
enum MinimalLine {
    kLineName = 1,
    kLineConvention = 2,
    kLineAngleUnit = 3,
    kLineGravity = 4,
    kLineJoints = 5,
    kLineJointName = 6,
    kLineType = 7,
    kLineTheta = 8,
    kLineD = 9,
    kLineA = 10,
    kLineAlpha = 11,
    kLineRange = 12,
    kLineVMax = 13,
    kLineAMax = 14,
    kLineLink = 15,
    kLineMass = 16,
    kLineCom = 17,
    kLineInertia = 18,
};

// The smallest valid robot: one revolute joint moving a 0.5 m rod, every optional field left out.
inline std::vector<std::string> minimal_robot_lines() {
    return {
        "name: one_joint",
        "dh_convention: standard",
        "angle_unit: deg",
        "gravity: [0, 0, -9.81]",
        "joints:",
        "  - name: j1",
        "    type: revolute",
        "    theta: 0",
        "    d: 0",
        "    a: 0.5",
        "    alpha: 0",
        "    range: [-180, 180]",
        "    v_max: 90",
        "    a_max: 180",
        "    link:",
        "      mass: 1.0",
        "      com: [-0.25, 0, 0]",
        "      inertia: {xx: 0.001, yy: 0.02, zz: 0.02}",
    };
}

inline std::string join_lines(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return text;
}

inline std::string minimal_robot() { return join_lines(minimal_robot_lines()); }

// The minimal robot with line `line` (1-based) replaced by `text`.
inline std::string replace_line(int line, const std::string& text) {
    std::vector<std::string> lines = minimal_robot_lines();
    lines.at(static_cast<std::size_t>(line - 1)) = text;
    return join_lines(lines);
}

// The minimal robot with line `line` removed.
inline std::string remove_line(int line) {
    std::vector<std::string> lines = minimal_robot_lines();
    lines.erase(lines.begin() + (line - 1));
    return join_lines(lines);
}

// The minimal robot with `text` inserted after line `line`: it becomes line `line + 1`.
inline std::string insert_after(int line, const std::string& text) {
    std::vector<std::string> lines = minimal_robot_lines();
    lines.insert(lines.begin() + line, text);
    return join_lines(lines);
}

// The minimal robot with `text` added at the end: its first line is line 19.
constexpr int kLineAppended = 19;
inline std::string append(const std::string& text) { return minimal_robot() + text; }

// The message of the InputError that loading the file at `path` throws. Any other exception
// escapes and fails the test; no exception fails it too.
inline std::string error_of_file(const std::string& path) {
    try {
        load_robot(path);
    } catch (const InputError& error) {
        return error.what();
    }
    FAIL("loading " << path << " threw no InputError");
    return {};
}

// The InputError message of loading `text` written to a file `bad.yaml`.
inline std::string error_of(const std::string& text) {
    const TempFolder folder;
    return error_of_file(folder.write("bad.yaml", text));
}

// A chain of n revolute joints, each moving a 0.1 m rod.
inline std::string chain_robot(int n) {
    std::string text = "name: chain\ndh_convention: standard\nangle_unit: rad\njoints:\n";
    for (int i = 1; i <= n; ++i) {
        text +=
            "  - {type: revolute, theta: 0, d: 0, a: 0.1, alpha: 0, range: [-3, 3], v_max: 1,"
            " a_max: 2, link: {mass: 0.5, com: [-0.05, 0, 0],"
            " inertia: {xx: 0.0001, yy: 0.0005, zz: 0.0005}}}\n";
    }
    return text;
}

}  // namespace robomech::test
