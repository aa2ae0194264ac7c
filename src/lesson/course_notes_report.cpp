// SPDX-License-Identifier: MIT
#include "lesson/course_notes_report.hpp"

#include <fmt/format.h>

#include <iostream>
#include <string>

#include "lesson/narration.hpp"

namespace robomech {

nlohmann::json print_part3_formulas(const std::vector<PrintedPart3Formula>& formulas,
                                    const Part3State& state) {
    nlohmann::json notes_json = nlohmann::json::array();
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> slips;
    for (const PrintedPart3Formula& f : formulas) {
        std::string verdict = "right";
        double gap = 0.0;
        if (f.printed_value) {
            gap = (f.printed_value(state) - f.correct_value(state)).cwiseAbs().maxCoeff();
            verdict = gap <= 1e-9 ? "agrees" : fmt::format("off by {:.4f}", gap);
        } else if (!f.slip.empty()) {
            verdict = "wording";
        }
        rows.push_back({f.name, f.printed, verdict});
        if (!f.slip.empty() && (!f.printed_value || gap > 1e-9))
            slips.push_back(fmt::format("Course notes, Part 3, {}: {}.", f.name, f.slip));
        notes_json.push_back({{"name", f.name},
                              {"printed", f.printed},
                              {"correct", f.correct},
                              {"slip", f.slip},
                              {"difference", gap}});
    }
    print_table({"quantity", "as printed", "here"}, rows);
    std::cout << '\n';
    for (const std::string& slip : slips) print_paragraph(slip);
    return notes_json;
}

}  // namespace robomech
