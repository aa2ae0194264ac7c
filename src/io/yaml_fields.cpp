// SPDX-License-Identifier: MIT
// Checked reading of YAML values with file, line and field path in every message.
#include "io/yaml_fields.hpp"

#include "model/input_error.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

namespace robomech::yaml_fields {
namespace {

enum class Parsed { Number, NotFinite, NotNumber };

// A plain scalar read as a number. Quoted scalars ('3', "3") and !!str are strings, not numbers.
// YAML's .nan/.inf spellings (and C's nan/inf) are recognised so the message can say why.
Parsed parse_number(const YAML::Node& node, double* value) {
    if (!node.IsScalar()) return Parsed::NotNumber;
    const std::string& tag = node.Tag();
    if (tag == "!" || tag == "tag:yaml.org,2002:str") return Parsed::NotNumber;
    const std::string& text = node.Scalar();
    std::string_view body = text;
    if (!body.empty() && (body.front() == '+' || body.front() == '-')) body.remove_prefix(1);
    std::string lower(body);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    static const std::array<std::string_view, 6> kNonFinite = {".nan", ".inf",     "nan",
                                                               "inf",  "infinity", ".infinity"};
    if (std::find(kNonFinite.begin(), kNonFinite.end(), lower) != kNonFinite.end())
        return Parsed::NotFinite;
    // from_chars takes no leading '+'; a second sign after it is not a number.
    std::string_view digits = text;
    if (!digits.empty() && digits.front() == '+') {
        digits.remove_prefix(1);
        if (!digits.empty() && (digits.front() == '+' || digits.front() == '-'))
            return Parsed::NotNumber;
    }
    if (digits.empty()) return Parsed::NotNumber;
    double parsed = 0.0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), parsed,
                                              std::chars_format::general);
    if (error == std::errc::invalid_argument || end != digits.data() + digits.size())
        return Parsed::NotNumber;
    if (error == std::errc::result_out_of_range) {
        // Overflow (1e999) is not finite; underflow (1e-999) is a tiny number, kept as strtod
        // rounds it.
        parsed = std::strtod(std::string(digits).c_str(), nullptr);
        if (!std::isfinite(parsed)) return Parsed::NotFinite;
    }
    if (!std::isfinite(parsed)) return Parsed::NotFinite;
    *value = parsed;
    return Parsed::Number;
}

std::string rule_text(NumberRule rule) {
    switch (rule) {
        case NumberRule::Positive:
            return "a number > 0";
        case NumberRule::NonNegative:
            return "a number >= 0";
        case NumberRule::UnitInterval:
            return "a number in [0, 1]";
        case NumberRule::Any:
            break;
    }
    return "a number";
}

bool satisfies(double value, NumberRule rule) {
    switch (rule) {
        case NumberRule::Positive:
            return value > 0.0;
        case NumberRule::NonNegative:
            return value >= 0.0;
        case NumberRule::UnitInterval:
            return value >= 0.0 && value <= 1.0;
        case NumberRule::Any:
            break;
    }
    return true;
}

std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& word : words) {
        if (!out.empty()) out += ", ";
        out += word;
    }
    return out;
}

std::string child_path(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
}

// Levenshtein distance, to suggest the allowed key a typo meant.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string count_text(std::size_t min_count, std::size_t max_count, const std::string& noun) {
    if (max_count == kUnlimited) {
        return min_count == 0 ? noun : fmt::format("at least {} {}", min_count, noun);
    }
    if (min_count == max_count) return fmt::format("{} {}", min_count, noun);
    if (max_count == min_count + 1) return fmt::format("{} or {} {}", min_count, max_count, noun);
    return fmt::format("{} to {} {}", min_count, max_count, noun);
}

// Listens to the parser only for where each document starts.
class DocumentStarts : public YAML::EventHandler {
public:
    std::vector<YAML::Mark> marks;
    void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
};

[[noreturn]] void fail_syntax(const std::string& source, const YAML::ParserException& e) {
    throw InputError(fmt::format("{}:{}: not valid YAML: {} (column {})", source, e.mark.line + 1,
                                 e.msg, e.mark.column + 1));
}

}  // namespace

YAML::Node load_one_document(const std::string& text, const std::string& source,
                             const std::string& kind) {
    try {
        // Count the documents first, stopping at the second: the parser does not advance past
        // a stray ',' and would report an empty document there forever.
        std::istringstream stream(text);
        YAML::Parser parser(stream);
        DocumentStarts starts;
        std::size_t documents = 0;
        while (documents < 2 && parser.HandleNextDocument(starts)) ++documents;
        if (documents == 2) {
            const YAML::Mark& second = starts.marks.at(1);
            const std::size_t at = static_cast<std::size_t>(std::max(0, second.pos));
            if (at < text.size() && text[at] == ',') {
                throw InputError(fmt::format(
                    "{}:{}: not valid YAML: a ',' outside a list [ ] or a map {{ }} (column {})",
                    source, second.line + 1, second.column + 1));
            }
            throw InputError(fmt::format("{}:{}: a second YAML document starts here; {} holds "
                                         "exactly one",
                                         source, second.line + 1, kind));
        }
        if (documents == 0) return YAML::Node(YAML::NodeType::Null);
        return YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        fail_syntax(source, e);
    } catch (const YAML::Exception& e) {
        throw InputError(fmt::format("{}: not valid YAML: {}", source, e.msg));
    }
}

int line_of(const YAML::Node& node, int fallback) {
    if (!node.IsDefined() || node.IsNull()) return fallback;
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) return fallback;
    return mark.line + 1;
}

std::string format_number(double value) { return fmt::format("{}", value); }

Field::Field(std::string source, YAML::Node node, std::string path, int line)
    : source_(std::move(source)), node_(std::move(node)), path_(std::move(path)), line_(line) {}

std::string Field::where() const {
    return fmt::format("{}:{}: {}", source_, line_, path_.empty() ? "top level" : "field '" + path_ + "'");
}

void Field::fail(const std::string& message) const { throw InputError(where() + ": " + message); }

std::string Field::describe() const {
    if (!node_.IsDefined() || node_.IsNull()) return "nothing (an empty value)";
    if (node_.IsMap()) return "a map";
    if (node_.IsSequence())
        return node_.size() == 1 ? "a list of 1 item"
                                 : fmt::format("a list of {} items", node_.size());
    double ignored = 0.0;
    const std::string& text = node_.Scalar();
    if (parse_number(node_, &ignored) != Parsed::NotNumber) return text;
    constexpr std::size_t kLongest = 60;
    if (text.size() > kLongest) return "\"" + text.substr(0, kLongest) + "...\"";
    return "\"" + text + "\"";
}

Field Field::item(std::size_t i) const {
    const YAML::Node element = node_[i];
    return Field(source_, element, fmt::format("{}[{}]", path_, i), line_of(element, line_));
}

FieldMap::FieldMap(const Field& field, std::vector<std::string> allowed) : field_(field) {
    const YAML::Node& node = field.node();
    if (!node.IsMap())
        field.fail(
            fmt::format("expected a map (keys: {}), got {}", join(allowed), field.describe()));
    for (auto it = node.begin(); it != node.end(); ++it) {
        // Copies, not references: yaml-cpp's iterator hands out a temporary pair, so a
        // reference to its `first` dangles at the end of the statement (ASan found it).
        const YAML::Node key_node = it->first;
        const YAML::Node value_node = it->second;
        const int key_line = line_of(key_node, field.line());
        if (!key_node.IsScalar()) {
            Field(field.source(), key_node, field.path(), key_line)
                .fail("keys must be plain names, got " +
                      Field(field.source(), key_node, "", key_line).describe() + " as a key");
        }
        const std::string key = key_node.Scalar();
        const Field value(field.source(), value_node, child_path(field.path(), key),
                          line_of(value_node, key_line));
        const Field at_key(field.source(), key_node, value.path(), key_line);
        for (const Entry& earlier : entries_) {
            if (earlier.key == key) {
                at_key.fail(fmt::format("duplicate key '{}' (first given at line {})", key,
                                        earlier.key_line));
            }
        }
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
            std::string hint;
            // Suggest only a close misspelling, and never for a one-letter key.
            std::size_t best = std::min<std::size_t>(3, key.size());
            for (const std::string& candidate : allowed) {
                const std::size_t distance = edit_distance(key, candidate);
                if (distance < best) {
                    best = distance;
                    hint = fmt::format(" (did you mean '{}'?)", candidate);
                }
            }
            at_key.fail(
                fmt::format("unknown key '{}'{}; allowed keys: {}", key, hint, join(allowed)));
        }
        entries_.push_back(Entry{key, key_line, value});
    }
}

bool FieldMap::has(const std::string& key) const { return optional(key).has_value(); }

Field FieldMap::required(const std::string& key) const {
    std::optional<Field> value = optional(key);
    if (!value) {
        Field(field_.source(), YAML::Node(), child_path(field_.path(), key), field_.line())
            .fail("required field is missing");
    }
    return *value;
}

std::optional<Field> FieldMap::optional(const std::string& key) const {
    for (const Entry& entry : entries_)
        if (entry.key == key) return entry.value;
    return std::nullopt;
}

double read_number(const Field& field, NumberRule rule) {
    double value = 0.0;
    switch (parse_number(field.node(), &value)) {
        case Parsed::NotNumber:
            field.fail(fmt::format("expected {}, got {}", rule_text(rule), field.describe()));
        case Parsed::NotFinite:
            field.fail(fmt::format("expected {}, got {} (NaN and infinity are not allowed)",
                                   rule_text(rule), field.describe()));
        case Parsed::Number:
            break;
    }
    if (!satisfies(value, rule))
        field.fail(fmt::format("expected {}, got {}", rule_text(rule), field.describe()));
    return value;
}

std::string read_string(const Field& field) {
    if (!field.node().IsScalar()) field.fail("expected a text (a name), got " + field.describe());
    const std::string text = field.node().Scalar();
    if (text.empty()) field.fail("expected a non-empty text, got \"\"");
    return text;
}

std::string read_choice(const Field& field, const std::vector<std::string>& choices) {
    const std::string allowed = "expected one of: " + join(choices);
    if (!field.node().IsScalar()) field.fail(allowed + "; got " + field.describe());
    const std::string text = field.node().Scalar();
    if (std::find(choices.begin(), choices.end(), text) == choices.end())
        field.fail(allowed + "; got " + field.describe());
    return text;
}

std::vector<double> read_numbers(const Field& field, std::size_t min_count, std::size_t max_count,
                                 NumberRule rule) {
    const YAML::Node& node = field.node();
    const std::string wanted = count_text(min_count, max_count, "numbers");
    if (!node.IsSequence() || node.size() < min_count || node.size() > max_count)
        field.fail(fmt::format("expected a list of {}, got {}", wanted, field.describe()));
    std::vector<double> values;
    values.reserve(node.size());
    for (std::size_t i = 0; i < node.size(); ++i)
        values.push_back(read_number(field.item(i), rule));
    return values;
}

Eigen::Vector3d read_vector3(const Field& field, NumberRule rule) {
    const std::vector<double> values = read_numbers(field, 3, 3, rule);
    return Eigen::Vector3d(values[0], values[1], values[2]);
}

std::vector<Field> read_list(const Field& field, std::size_t min_items, std::size_t max_items,
                             const std::string& item_name) {
    const YAML::Node& node = field.node();
    const std::string wanted = count_text(min_items, max_items, item_name);
    if (!node.IsSequence())
        field.fail(fmt::format("expected a list of {}, got {}", wanted, field.describe()));
    if (node.size() < min_items || node.size() > max_items)
        field.fail(fmt::format("expected a list of {}, got {}", wanted, node.size()));
    std::vector<Field> items;
    items.reserve(node.size());
    for (std::size_t i = 0; i < node.size(); ++i) items.push_back(field.item(i));
    return items;
}

}  // namespace robomech::yaml_fields
