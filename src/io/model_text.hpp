// SPDX-License-Identifier: MIT
// Numbers and names as the model writers (io/urdf_writer, io/mjcf_writer, io/robot_yaml_writer)
// put them in text: every double with 17 significant digits, so a written model reads back to
// the same doubles; names and paths escaped for XML. Tested through the writers'
// round trips (tests/bench/export_peers_test.cpp, tests/io/robot_yaml_writer_test.cpp).
#pragma once

#include <initializer_list>
#include <set>
#include <string>

namespace robomech::model_text {

// "%.17g", with -0 written as 0.
std::string number(double value);
// Numbers separated by single spaces.
std::string numbers(std::initializer_list<double> values);
// A mesh path as a written file names it: relative to `directory` (the written file's folder)
// when it is given and the mesh is near (at most two folders up), else absolute.
std::string mesh_path_from(const std::string& mesh, const std::string& directory);
// Names for a written model, each used once ("link", "link_2", ...): MJCF and URDF refuse a
// repeated name, a robot file does not. `plain` keeps letters, digits, '_' and '-' only (URDF
// names become ROS frame names), the rest becoming '_'.
class UniqueNames {
public:
    explicit UniqueNames(bool plain) : plain_(plain) {}
    std::string make(const std::string& wanted);

private:
    bool plain_;
    std::set<std::string> used_;
};

// & < > " ' as entities XML and HTML both read (the report's html::escape is this one).
std::string escape(const std::string& text);

}  // namespace robomech::model_text
