// SPDX-License-Identifier: MIT
// Checked reading of YAML values with file, line and field path in every message.
#include "io/yaml_fields.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include "io/number_text.hpp"
#include "math/input_error.hpp"

namespace robomech::yaml_fields {
namespace {

enum class Parsed { Number, NotFinite, TooSmall, NotNumber };

// A plain scalar read as a number, with the grammar of io/number_text.hpp. Quoted scalars ('3',
// "3") and !!str are strings, not numbers. YAML's .nan/.inf spellings (and C's nan/inf) are
// recognised so the message can say why.
Parsed parse_number(const YAML::Node& node, double* value) {
    if (!node.IsScalar()) return Parsed::NotNumber;
    const std::string& tag = node.Tag();
    if (tag == "!" || tag == "tag:yaml.org,2002:str") return Parsed::NotNumber;
    const NumberText number = read_number_text(node.Scalar());
    switch (number.kind) {
        case NumberTextKind::Number:
            *value = number.value;
            return Parsed::Number;
        case NumberTextKind::NotFinite:
            return Parsed::NotFinite;
        case NumberTextKind::TooSmall:
            return Parsed::TooSmall;
        case NumberTextKind::NotNumber:
            break;
    }
    return Parsed::NotNumber;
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

// Listens to the parser for where each document starts, and counts what the document would
// make yaml-cpp build: each node once, an alias as many nodes as the value it repeats. Stops
// the read (throws) as soon as the count or the nesting passes its bound, so a file crafted to
// expand (aliases of aliases) or to exhaust the memory is refused after reading a part of it.
class DocumentEvents : public YAML::EventHandler {
public:
    DocumentEvents(std::string source, std::string kind)
        : source_(std::move(source)), kind_(std::move(kind)) {}

    std::vector<YAML::Mark> marks;
    void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        const auto it = anchor_sizes_.find(anchor);
        add(mark, it == anchor_sizes_.end() ? 1 : it->second);
    }
    void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  const std::string&) override {
        leaf(mark, anchor);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        open(mark, anchor);
    }
    void OnSequenceEnd() override { close(); }
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override {
        open(mark, anchor);
    }
    void OnMapEnd() override { close(); }

private:
    struct Open {
        YAML::anchor_t anchor;
        std::size_t count_before;
    };
    void add(const YAML::Mark& mark, std::size_t nodes) {
        count_ += nodes;
        if (count_ > kMaxYamlNodes)
            throw InputError(fmt::format(
                "{}:{}: the file describes more than {} YAML values (each alias counted as the "
                "values it repeats); {} needs far fewer: is it the right file?",
                source_, mark.line + 1, kMaxYamlNodes, kind_));
    }
    void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
        add(mark, 1);
        if (anchor != YAML::NullAnchor) anchor_sizes_[anchor] = 1;
    }
    void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
        add(mark, 1);
        if (static_cast<int>(stack_.size()) >= kMaxYamlDepth)
            throw InputError(
                fmt::format("{}:{}: lists and maps nested more than {} deep; {} "
                            "needs a few levels",
                            source_, mark.line + 1, kMaxYamlDepth, kind_));
        stack_.push_back({anchor, count_ - 1});
    }
    void close() {
        if (stack_.empty()) return;
        const Open done = stack_.back();
        stack_.pop_back();
        if (done.anchor != YAML::NullAnchor)
            anchor_sizes_[done.anchor] = count_ - done.count_before;
    }

    std::string source_, kind_;
    std::size_t count_ = 0;
    std::vector<Open> stack_;
    std::map<YAML::anchor_t, std::size_t> anchor_sizes_;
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
        check_text_encoding(text, source);
        std::istringstream stream(text);
        YAML::Parser parser(stream);
        DocumentEvents starts(source, kind);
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
            throw InputError(
                fmt::format("{}:{}: a second YAML document starts here; {} holds "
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

void check_text_encoding(const std::string& text, const std::string& source) {
    int line = 1;
    std::size_t line_start = 0;
    for (std::size_t k = 0; k < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[k]);
        const auto refuse = [&](const std::string& what) {
            throw InputError(
                fmt::format("{}:{}: the file is not valid UTF-8 text ({} at column "
                            "{}); save it as UTF-8",
                            source, line, what, k - line_start + 1));
        };
        if (c == 0) refuse("a NUL byte");
        if (c == '\n') {
            ++line, ++k, line_start = k;
            continue;
        }
        if (c < 0x80) {
            ++k;
            continue;
        }
        // The length of the sequence from its first byte, and the smallest code point it may
        // encode (a longer form than needed is not UTF-8).
        const int length = (c & 0xe0) == 0xc0   ? 2
                           : (c & 0xf0) == 0xe0 ? 3
                           : (c & 0xf8) == 0xf0 ? 4
                                                : 0;
        if (length == 0 || k + length > text.size()) refuse(fmt::format("byte 0x{:02x}", c));
        unsigned code = c & (0x7f >> length);
        for (int j = 1; j < length; ++j) {
            const unsigned char next = static_cast<unsigned char>(text[k + j]);
            if ((next & 0xc0) != 0x80) refuse(fmt::format("byte 0x{:02x}", c));
            code = (code << 6) | (next & 0x3f);
        }
        static const unsigned kSmallest[5] = {0, 0, 0x80, 0x800, 0x10000};
        if (code < kSmallest[length] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff))
            refuse(fmt::format("byte 0x{:02x}", c));
        k += length;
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
    return fmt::format("{}:{}: {}", source_, line_,
                       path_.empty() ? "top level" : "field '" + path_ + "'");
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
        case Parsed::TooSmall:
            field.fail(fmt::format("expected {}, got {}, which {}", rule_text(rule),
                                   field.describe(),
                                   describe_number_problem(NumberTextKind::TooSmall)));
        case Parsed::Number:
            break;
    }
    if (!satisfies(value, rule))
        field.fail(fmt::format("expected {}, got {}", rule_text(rule), field.describe()));
    return value;
}

double read_number_in(const Field& field, const PhysicalRange& range, const TypedUnit& unit) {
    const std::string wanted = describe_range(range, unit.per_si, unit.name);
    double value = 0.0;
    switch (parse_number(field.node(), &value)) {
        case Parsed::NotNumber:
            field.fail(fmt::format("expected {}, got {}", wanted, field.describe()));
        case Parsed::NotFinite:
            field.fail(fmt::format("expected {}, got {} (NaN and infinity are not allowed)", wanted,
                                   field.describe()));
        case Parsed::TooSmall:
            field.fail(fmt::format("expected {}, got {}, which {}", wanted, field.describe(),
                                   describe_number_problem(NumberTextKind::TooSmall)));
        case Parsed::Number:
            break;
    }
    if (!is_in_range(value / unit.per_si, range))
        field.fail(fmt::format("expected {}, got {}", wanted, field.describe()));
    return value;
}

std::vector<double> read_numbers_in(const Field& field, std::size_t min_count,
                                    std::size_t max_count, const PhysicalRange& range,
                                    const TypedUnit& unit) {
    const YAML::Node& node = field.node();
    const std::string wanted = count_text(min_count, max_count, "numbers");
    if (!node.IsSequence() || node.size() < min_count || node.size() > max_count)
        field.fail(fmt::format("expected a list of {}, got {}", wanted, field.describe()));
    std::vector<double> values;
    values.reserve(node.size());
    for (std::size_t i = 0; i < node.size(); ++i)
        values.push_back(read_number_in(field.item(i), range, unit));
    return values;
}

Eigen::Vector3d read_vector3_in(const Field& field, const PhysicalRange& range,
                                const TypedUnit& unit) {
    const std::vector<double> values = read_numbers_in(field, 3, 3, range, unit);
    return Eigen::Vector3d(values[0], values[1], values[2]);
}

namespace {
std::string read_checked_text(const Field& field, bool line_breaks_allowed) {
    if (!field.node().IsScalar()) field.fail("expected a text (a name), got " + field.describe());
    const std::string text = field.node().Scalar();
    if (text.empty()) field.fail("expected a non-empty text, got \"\"");
    for (std::size_t k = 0; k < text.size(); ++k) {
        const unsigned char c = static_cast<unsigned char>(text[k]);
        const bool allowed_break = line_breaks_allowed && (c == '\n' || c == '\t');
        if ((c < 0x20 || c == 0x7f) && !allowed_break)
            field.fail(
                fmt::format("the text holds a control character (0x{:02x}) at position "
                            "{}; names and paths must be printable",
                            c, k + 1));
    }
    return text;
}
}  // namespace

std::string read_string(const Field& field) { return read_checked_text(field, false); }

std::string read_text(const Field& field) { return read_checked_text(field, true); }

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
