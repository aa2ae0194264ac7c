// SPDX-License-Identifier: MIT
#include "lesson/lesson_cli.hpp"

#include <cctype>
#include <filesystem>
#include <iostream>

#include "io/atomic_file.hpp"
#include "io/course_units.hpp"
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

std::string LessonCli::describe_option_in(const std::string& message) const {
    const CLI::Option* named = nullptr;
    for (const CLI::Option* option : app_.get_options()) {
        for (const std::string& name : option->get_lnames()) {
            const std::string flag = "--" + name;
            const std::size_t at = message.find(flag);
            const bool whole = at != std::string::npos &&
                               (at + flag.size() == message.size() ||
                                !(std::isalnum(static_cast<unsigned char>(message[at + flag.size()])) ||
                                  message[at + flag.size()] == '-'));
            if (whole) named = option;
        }
    }
    if (named == nullptr) return "";
    const std::string type = named->get_type_name();
    const std::string takes = type == "INT"     ? "a whole number"
                              : type == "FLOAT" ? "a number"
                                                : "a value";
    return "\n" + named->get_name(false, true) + " takes " + takes + ": " + named->get_description();
}

int LessonCli::run(int argc, char** argv, const std::function<int(const Robot&)>& body) {
    try {
        app_.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app_.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app_.exit(e);
    } catch (const CLI::ExtrasError& e) {
        // Often a value CLI11 took for an option ("-inf") or one value too many.
        std::cerr << program_ << ": error: " << e.what()
                  << "\nEach option takes its values right after it; a value is a finite number."
                  << "\nRun with --help for the options.\n";
        return kExitBadInput;
    } catch (const CLI::ConversionError& e) {
        // "Could not convert: --frames = ten": add what the option takes.
        std::cerr << program_ << ": error: " << e.what() << describe_option_in(e.what())
                  << "\nRun with --help for the options.\n";
        return kExitBadInput;
    } catch (const CLI::ParseError& e) {
        std::cerr << program_ << ": error: " << e.what() << "\nRun with --help for the options.\n";
        return kExitBadInput;
    }
    try {
        const Robot robot = load_robot_or_default(robot_file_);
        // Fail fast, before a long computation, on an output that could not be written.
        if (!json_path_.empty()) check_output_path(json_path_, "--json");
        if (figures_enabled() || app_.count("--output") > 0)
            check_output_folder(output_folder_, "--output");
        return body(robot);
    } catch (const InputError& e) {
        std::cerr << program_ << ": error: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << program_ << ": internal error: " << e.what() << '\n';
        return kExitInternalError;
    }
}

void check_motion_has_length(const Robot& robot, const Eigen::VectorXd& q_initial,
                             const Eigen::VectorXd& q_final, const std::string& goal_option) {
    constexpr double kZeroLength = 1e-12;
    if ((q_final - q_initial).cwiseAbs().maxCoeff() > kZeroLength) return;
    throw InputError(goal_option + ": the goal equals the start (" +
                     format_joint_values(robot, q_initial) +
                     "): a motion of zero length has no trajectory; give a goal that moves at "
                     "least one joint");
}

std::string LessonCli::output_folder() const {
    std::error_code ec;
    std::filesystem::create_directories(output_folder_, ec);
    if (ec || !std::filesystem::is_directory(output_folder_)) {
        throw InputError("--output: cannot create folder '" + output_folder_ + "': " +
                         (ec ? ec.message() : "a file of that name is in the way"));
    }
    return output_folder_;
}

void LessonCli::write_json(const nlohmann::json& document) const {
    if (json_path_.empty()) return;
    write_file_atomically(json_path_, document.dump(2) + "\n", "--json");
}

}  // namespace robomech
