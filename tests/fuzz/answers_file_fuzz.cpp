// SPDX-License-Identifier: MIT
// Fuzzes the answers-file reader of the report (src/report/answers_file.hpp) from text: any
// input must either parse or be refused with robomech::InputError. Any other exception, a crash,
// a sanitizer report, a leak or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "math/input_error.hpp"
#include "report/answers_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const robomech::AnswersFile file = robomech::parse_answers(text, "<fuzz>");
        if (file.answers.empty()) __builtin_trap();  // parse_answers requires at least one
    } catch (const robomech::InputError&) {
        // refused with a message: what bad input must get
    }
    return 0;
}
