// SPDX-License-Identifier: MIT
// Checked reading of YAML values: every value carries the file, the 1-based line and the field
// path it came from, so that every complaint reads "FILE:LINE: field 'joints[2].link.mass': ...".
// Maps are checked once for duplicate keys (yaml-cpp 0.7 keeps them silently) and unknown keys.
// Internal to src/io: yaml-cpp stays out of the public headers. Format: docs/robot-file.md.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/physical_ranges.hpp"

namespace robomech::yaml_fields {

// What a number must satisfy besides being finite (NaN and infinity are always refused).
enum class NumberRule { Any, Positive, NonNegative, UnitInterval };

// One value of the file with where it came from.
class Field {
public:
    Field(std::string source, YAML::Node node, std::string path, int line);

    const YAML::Node& node() const { return node_; }
    const std::string& source() const { return source_; }
    const std::string& path() const { return path_; }  // "" for the top level
    int line() const { return line_; }                 // 1-based

    // "SOURCE:LINE: field 'PATH'" ("SOURCE:LINE: top level" for the top level).
    std::string where() const;
    // Throws robomech::InputError("SOURCE:LINE: field 'PATH': MESSAGE").
    [[noreturn]] void fail(const std::string& message) const;
    // The value as a message shows it: -3, "heavy", .nan, a map, a list of 2 items, nothing.
    std::string describe() const;
    // Item i of a list; the caller has checked that the value is a list.
    Field item(std::size_t i) const;

private:
    std::string source_;
    YAML::Node node_;
    std::string path_;
    int line_;
};

// A map whose keys are checked on construction: plain names, no duplicates, all in `allowed`.
class FieldMap {
public:
    FieldMap(const Field& field, std::vector<std::string> allowed);

    const Field& field() const { return field_; }
    bool has(const std::string& key) const;
    // A missing required key is reported at the line of this map.
    Field required(const std::string& key) const;
    std::optional<Field> optional(const std::string& key) const;

private:
    struct Entry {
        std::string key;
        int key_line;
        Field value;
    };
    Field field_;
    std::vector<Entry> entries_;
};

// The one YAML document of `text`, or a null node when the text holds none (empty, comments).
// Throws InputError "SOURCE:LINE: not valid YAML: MESSAGE (column C)" on a syntax error and
// "SOURCE:LINE: a second YAML document starts here; KIND holds exactly one" (KIND: "a robot
// file") when there are more. Use it instead of YAML::LoadAll, which in yaml-cpp 0.7 never
// returns (and fills the memory) on a ',' outside a flow collection, e.g. the text "[a],".
// Before the document is built, it is read once as a stream of events, which bounds what the
// file may make yaml-cpp build: at most kMaxYamlNodes nodes counting every alias as the size of
// what it repeats (so "a billion laughs" is refused after reading, never expanded), and nesting
// at most kMaxYamlDepth deep. The text must be valid UTF-8 without NUL bytes.
YAML::Node load_one_document(const std::string& text, const std::string& source,
                             const std::string& kind);
constexpr std::size_t kMaxYamlNodes = 100000;
constexpr int kMaxYamlDepth = 64;

// InputError "SOURCE:LINE: the file is not valid UTF-8 (byte 0xff at column 7)" (or a NUL byte):
// YAML requires UTF-8, and every name read from the file goes into a JSON file.
void check_text_encoding(const std::string& text, const std::string& source);

// The 1-based line of a node; `fallback` for an empty value (whose mark is the next token's).
int line_of(const YAML::Node& node, int fallback);

double read_number(const Field& field, NumberRule rule = NumberRule::Any);

// The unit a value is typed in, relative to SI: degrees are {180/π, "°"}, SI itself {1, ""}.
struct TypedUnit {
    double per_si = 1.0;
    std::string name;  // empty: the range's own SI unit
};
// A number inside its physical range (given in SI), typed in `unit`; returns it as typed.
// "FILE:LINE: field 'joints[0].a': expected a length in [-1000, 1000] m, got 1e308".
double read_number_in(const Field& field, const PhysicalRange& range, const TypedUnit& unit = {});
std::vector<double> read_numbers_in(const Field& field, std::size_t min_count,
                                    std::size_t max_count, const PhysicalRange& range,
                                    const TypedUnit& unit = {});
Eigen::Vector3d read_vector3_in(const Field& field, const PhysicalRange& range,
                                const TypedUnit& unit = {});

// A scalar as text, not empty, holding no control character (a name, a path: it goes to the
// terminal and into JSON). The file's text as a whole is valid UTF-8 (check_text_encoding).
std::string read_string(const Field& field);
// A free text (a description): as read_string, but line breaks and tabs are allowed.
std::string read_text(const Field& field);
// A scalar that must be one of `choices` (exact, case-sensitive).
std::string read_choice(const Field& field, const std::vector<std::string>& choices);
// A list of min_count..max_count numbers.
std::vector<double> read_numbers(const Field& field, std::size_t min_count, std::size_t max_count,
                                 NumberRule rule = NumberRule::Any);
Eigen::Vector3d read_vector3(const Field& field, NumberRule rule = NumberRule::Any);
// A list of min_items..max_items values of any kind, each with its path `PATH[i]`;
// max_items = kUnlimited for no upper bound.
constexpr std::size_t kUnlimited = static_cast<std::size_t>(-1);
std::vector<Field> read_list(const Field& field, std::size_t min_items, std::size_t max_items,
                             const std::string& item_name);

// Number formatting for messages: shortest text that reads back the same double.
std::string format_number(double value);

}  // namespace robomech::yaml_fields
