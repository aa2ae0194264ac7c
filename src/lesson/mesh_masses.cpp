// SPDX-License-Identifier: MIT
#include "lesson/mesh_masses.hpp"

#include <fmt/format.h>

#include <iostream>

#include "io/course_units.hpp"
#include "render/mass_from_meshes.hpp"

namespace robomech {

void add_mass_from_meshes_option(LessonCli& cli, std::string& density_text) {
    cli.app().add_option("--mass-from-meshes", density_text,
                         "Each link's mass properties from its meshes at this density (kg/m³)");
}

double parse_mass_from_meshes(const std::string& density_text) {
    return density_text.empty()
               ? 0.0
               : parse_number_in(density_text, "--mass-from-meshes", physical::kDensity);
}

Robot apply_mass_from_meshes(const Robot& robot, double density) {
    return density > 0.0 ? with_mass_from_meshes(robot, density) : robot;
}

nlohmann::json describe_mass_from_meshes(const Robot& robot, double density) {
    if (!(density > 0.0)) return nullptr;
    std::string masses;
    nlohmann::json link_masses = nlohmann::json::array();
    for (int i = 1; i <= robot.dof(); ++i) {
        const double mass = robot.links[i - 1].inertia.mass;
        masses += fmt::format("{}m{} = {:.3f} kg", i > 1 ? ", " : "", i, mass);
        link_masses.push_back(mass);
    }
    std::cout << fmt::format(
        "--mass-from-meshes: each link's mass, centre of mass and inertia from "
        "its meshes at ρ = {:g} kg/m³ (divergence theorem): {}\n",
        density, masses);
    return {{"density", density}, {"link_masses", link_masses}};
}

}  // namespace robomech
