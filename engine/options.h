// Run-time switches of the techniques, declared once (name, kind, values, default, help) and
// turned into command-line flags, overlay widgets and bench sweeps by generic code. A value is
// kept as the text a user would type ("exact", "off", "0.5", "auto") and read back typed.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace medusa {

enum class OptionKind {
    Choice,  // one of `choices` (case-insensitive on input)
    Toggle,  // "on" or "off"
    Scale,   // a number in (min, max], or "auto" where `allowAuto`
};

// The bench's variants of an option: each value in turn, compared on the total GPU time of the
// passes in `groups` (pass groups, see TechniqueInfo::benchGroups; empty: every pass of the
// frame), as a ratio to the first value.
struct Sweep {
    std::vector<std::string> values;
    std::vector<std::string> groups;
};

struct Option {
    std::string name;  // the flag without its dashes ("bump-form"), also the overlay label
    std::string help;
    OptionKind kind = OptionKind::Choice;
    std::vector<std::string> choices;  // Choice
    float min = 0.0f, max = 1.0f;      // Scale: a value must lie in (min, max]
    bool allowAuto = false;            // Scale: "auto" is a value
    std::string defaultValue;
    std::string shotKey;  // a scene shot may set this option under this key ("" = it may not)
    Sweep sweep;          // empty values: not swept by the bench

    // `text` in canonical form ("Exact" -> "exact"), or nullopt with `why` set.
    std::optional<std::string> normalize(const std::string& text, std::string& why) const;
    // What values look like, for help texts and messages: "schlick|exact", "auto|(0, 1]".
    std::string value_syntax() const;
    // The same in words, for messages: "one of schlick, exact", "in (0, 1] or auto".
    std::string describe() const;
};

// The value of every option of a frame. Values are layered: an option's default, under the
// shot's value (set_from_shot), under an explicit value (command line, overlay, bench).
class OptionValues {
public:
    OptionValues() = default;
    explicit OptionValues(const std::vector<const Option*>& options);

    // An explicit value; throws InputError naming the option when `text` is not one of its values.
    void set(const Option& option, const std::string& text);
    // Applies a shot's values (json, as written in the scene) to every option not set explicitly;
    // options the shot does not mention go back to their default.
    void set_from_shot(const nlohmann::json& shotOptions);
    bool is_explicit(const Option& option) const { return explicit_.count(option.name) > 0; }

    const std::string& text(const Option& option) const;
    int choice(const Option& option) const;                  // index into option.choices
    bool toggle(const Option& option) const;                 // "on"
    std::optional<float> scale(const Option& option) const;  // nullopt for "auto"

    const std::vector<const Option*>& options() const { return options_; }

private:
    std::vector<const Option*> options_;
    std::map<std::string, std::string> values_;
    std::set<std::string> explicit_;
};

// Parses the scene's value of an option for a shot (a number or a string); throws InputError
// "<where>: <why>" when it is not one of the option's values.
std::string option_value_from_json(const Option& option, const nlohmann::json& value, const std::string& where);

}  // namespace medusa
