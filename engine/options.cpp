#include "options.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "params.h"
#include "scene.h"

namespace medusa {

namespace {

std::string lower(std::string text)
{
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

std::string join(const std::vector<std::string>& items, const char* separator)
{
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
    return out;
}

// A short decimal form of a number ("0.5", "1e-06").
std::string format_number(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::optional<float> parse_number(const std::string& text)
{
    size_t used = 0;
    float value = 0.0f;
    try {
        value = std::stof(text, &used);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    if (used != text.size()) return std::nullopt;
    return value;
}

}  // namespace

std::string Option::value_syntax() const
{
    switch (kind) {
    case OptionKind::Choice: return join(choices, "|");
    case OptionKind::Toggle: return "on|off";
    case OptionKind::Scale:
        return std::string(allowAuto ? "auto|" : "") + "(" + format_number(min) + ", " + format_number(max) + "]";
    }
    return {};
}

std::string Option::describe() const
{
    switch (kind) {
    case OptionKind::Choice: return "one of " + join(choices, ", ");
    case OptionKind::Toggle: return "on or off";
    case OptionKind::Scale:
        return "in (" + format_number(min) + ", " + format_number(max) + "]" + (allowAuto ? " or auto" : "");
    }
    return {};
}

std::optional<std::string> Option::normalize(const std::string& text, std::string& why) const
{
    const std::string canonical = lower(text);
    switch (kind) {
    case OptionKind::Choice:
        if (std::find(choices.begin(), choices.end(), canonical) != choices.end()) return canonical;
        break;
    case OptionKind::Toggle:
        if (canonical == "on" || canonical == "off") return canonical;
        break;
    case OptionKind::Scale: {
        if (allowAuto && canonical == "auto") return canonical;
        const std::optional<float> value = parse_number(text);
        if (value && *value > min && *value <= max) return text;
        break;
    }
    }
    why = "'" + text + "' is not " + describe();
    return std::nullopt;
}

OptionValues::OptionValues(const std::vector<const Option*>& options) : options_(options)
{
    for (const Option* option : options) values_[option->name] = option->defaultValue;
}

void OptionValues::set(const Option& option, const std::string& text)
{
    std::string why;
    const std::optional<std::string> value = option.normalize(text, why);
    if (!value) throw InputError("--" + option.name + ": " + why);
    values_[option.name] = *value;
    explicit_.insert(option.name);
}

void OptionValues::set_from_shot(const nlohmann::json& shotOptions)
{
    for (const Option* option : options_) {
        if (is_explicit(*option)) continue;
        values_[option->name] = option->defaultValue;
        if (option->shotKey.empty() || !shotOptions.contains(option->shotKey)) continue;
        values_[option->name] = option_value_from_json(*option, shotOptions[option->shotKey], option->shotKey);
    }
}

const std::string& OptionValues::text(const Option& option) const
{
    const auto found = values_.find(option.name);
    if (found == values_.end()) throw std::logic_error("option '" + option.name + "' is not registered");
    return found->second;
}

int OptionValues::choice(const Option& option) const
{
    const std::string& value = text(option);
    const auto found = std::find(option.choices.begin(), option.choices.end(), value);
    return int(found - option.choices.begin());
}

bool OptionValues::toggle(const Option& option) const
{
    return text(option) == "on";
}

std::optional<float> OptionValues::scale(const Option& option) const
{
    const std::string& value = text(option);
    if (value == "auto") return std::nullopt;
    return parse_number(value);
}

std::string option_value_from_json(const Option& option, const nlohmann::json& value, const std::string& where)
{
    std::string text;
    if (value.is_string())
        text = value.get<std::string>();
    else if (value.is_number())
        text = format_number(value.get<double>());
    else if (value.is_boolean() && option.kind == OptionKind::Toggle)
        text = value.get<bool>() ? "on" : "off";
    else
        throw InputError(where + ": must be " + option.describe() + ", got a " + value.type_name());
    std::string why;
    const std::optional<std::string> normalized = option.normalize(text, why);
    if (!normalized) throw InputError(where + ": must be " + option.describe() + ", got " + abbreviated(value));
    return *normalized;
}

}  // namespace medusa
