// SPDX-License-Identifier: MIT
#include "lesson/course_notes_report.hpp"

#include <fmt/format.h>

#include <iostream>

#include "lesson/narration.hpp"

namespace robomech {

nlohmann::json print_course_notes_formulas(int part, const std::vector<EvaluatedFormula>& formulas) {
    nlohmann::json notes_json = nlohmann::json::array();
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> slips;
    for (const EvaluatedFormula& f : formulas) {
        std::string verdict = "right";
        if (f.evaluated)
            verdict = f.agrees ? "agrees" : fmt::format("off by {:.4g}", f.difference);
        else if (!f.slip.empty())
            verdict = "wording";
        rows.push_back({f.name, f.printed, verdict});
        // A formula whose slip does not show at this particular state is not reported as one.
        if (!f.slip.empty() && (!f.evaluated || !f.agrees))
            slips.push_back(fmt::format("Course notes, Part {}, {}: {}.", part, f.name, f.slip));
        notes_json.push_back({{"name", f.name},
                              {"printed", f.printed},
                              {"correct", f.correct},
                              {"slip", f.slip},
                              {"difference", f.difference}});
    }
    print_table({"quantity", "as printed", "here"}, rows);
    std::cout << '\n';
    for (const std::string& slip : slips) print_paragraph(slip);
    return notes_json;
}

}  // namespace robomech
