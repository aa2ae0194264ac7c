// SPDX-License-Identifier: MIT
#include "lesson/lesson_cli.hpp"

#include <filesystem>
#include <iostream>

#include "io/atomic_file.hpp"
#include "io/robot_file.hpp"
#include "model/input_error.hpp"

namespace robomech {

LessonCli::LessonCli(std::string program, std::string description)
    : program_(std::move(program)), app_(std::move(description), program_) {
    app_.add_option("--robot", robot_file_,
                    "Robot description file (YAML, see docs/robot-file.md). Default: the course "
                    "robot, robots/cylindrical.yaml, built into the program");
    app_.add_option("--json", json_path_, "Write the results to this JSON file (SI units)");
    output_folder_ = "output/" + program_;
    app_.add_option("--output", output_folder_,
                    "Folder for this lesson's figures and pictures (default output/<lesson>)");
    app_.add_flag("--no-figures", no_figures_, "Skip figures and rendering (fast runs)");
    app_.footer(
        "Units: joint values on the command line are in degrees for revolute joints and in\n"
        "metres for prismatic joints, as in the course tables. Every JSON output is SI (rad, m).\n"
        "Exit codes: 0 all cross-checks pass, 1 a cross-check failed, 2 bad input.");
}

void LessonCli::add_joint_values_option(const std::string& name, std::vector<std::string>& texts,
                                        const std::string& description) {
    app_.add_option(name, texts, description + " (one value per joint: degrees for revolute, "
                                               "metres for prismatic)")
        ->expected(1, 50)
        ->allow_extra_args();
}

int LessonCli::run(int argc, char** argv, const std::function<int(const Robot&)>& body) {
    try {
        app_.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app_.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app_.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << program_ << ": error: " << e.what() << "\nRun with --help for the options.\n";
        return kExitBadInput;
    }
    try {
        const Robot robot = load_robot_or_default(robot_file_);
        if (!json_path_.empty()) check_output_path(json_path_, "--json");
        return body(robot);
    } catch (const InputError& e) {
        std::cerr << program_ << ": error: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << program_ << ": internal error: " << e.what() << '\n';
        return kExitInternalError;
    }
}

std::string LessonCli::output_folder() const {
    std::error_code ec;
    std::filesystem::create_directories(output_folder_, ec);
    if (ec || !std::filesystem::is_directory(output_folder_))
        throw InputError("--output: cannot create folder '" + output_folder_ + "': " + ec.message());
    return output_folder_;
}

void LessonCli::write_json(const nlohmann::json& document) const {
    if (json_path_.empty()) return;
    write_file_atomically(json_path_, document.dump(2) + "\n", "--json");
}

}  // namespace robomech
