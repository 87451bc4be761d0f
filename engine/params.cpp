#include "params.h"

#include <cmath>

namespace medusa {

namespace {

std::string format_number(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

}  // namespace

bool Range::contains(double value) const
{
    if (!std::isfinite(value) || std::abs(value) > kMaxParameterMagnitude) return false;
    const bool aboveLo = openLo ? value > lo : value >= lo;
    const bool belowHi = openHi ? value < hi : value <= hi;
    return aboveLo && belowHi;
}

std::string Range::describe() const
{
    return std::string(openLo ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (openHi ? ")" : "]");
}

namespace {

constexpr int kMaxShownDepth = 4;  // deeper arrays and objects are shown as [...] and {...}

void append_abbreviated(const nlohmann::json& value, size_t limit, int depth, std::string& out);

// The elements of an array or the members of an object, until `out` reaches `limit` characters.
void append_elements(const nlohmann::json& value, size_t limit, int depth, std::string& out)
{
    size_t shown = 0;
    for (auto it = value.begin(); it != value.end(); ++it, ++shown) {
        if (out.size() >= limit) {
            out += ", ... (" + std::to_string(value.size() - shown) + " more)";
            return;
        }
        if (shown > 0) out += ", ";
        if (value.is_object()) {
            append_abbreviated(it.key(), limit, depth + 1, out);
            out += ": ";
        }
        append_abbreviated(*it, limit, depth + 1, out);
    }
}

// Appends at most about `limit` characters of `value`'s JSON text, in work bounded by the limit
// (never the whole dump of a long value).
void append_abbreviated(const nlohmann::json& value, size_t limit, int depth, std::string& out)
{
    using json = nlohmann::json;
    if (value.is_string()) {
        const std::string& s = value.get_ref<const std::string&>();
        const size_t room = limit > out.size() ? std::max<size_t>(limit - out.size(), 8) : 8;
        if (s.size() <= room) {
            out += json(s).dump(-1, ' ', false, json::error_handler_t::replace);
        } else {
            const std::string cut = json(s.substr(0, room)).dump(-1, ' ', false, json::error_handler_t::replace);
            out += cut.substr(0, cut.size() - 1) + "... (" + std::to_string(s.size()) + " characters)\"";
        }
    } else if (value.is_array() || value.is_object()) {
        const char* brackets = value.is_array() ? "[]" : "{}";
        out += brackets[0];
        if (depth >= kMaxShownDepth && !value.empty())
            out += "...";
        else
            append_elements(value, limit, depth, out);
        out += brackets[1];
    } else {
        out += value.dump();
    }
}

}  // namespace

std::string shortened(const std::string& text, size_t limit)
{
    return text.size() > limit ? text.substr(0, limit) + "..." : text;
}

std::string abbreviated(const nlohmann::json& value, size_t limit)
{
    std::string out;
    append_abbreviated(value, limit, 0, out);
    return out;
}

ParamReader::ParamReader(const std::string& file, const Object& object) : file_(file), object_(object) {}

void ParamReader::fail(const std::string& key, const std::string& what) const
{
    const std::string name = shortened(object_.name), shownKey = shortened(key);
    if (object_.keyPath.empty())
        throw InputError(file_ + ": object '" + name + "': material." + shownKey + ": " + what);
    throw InputError(file_ + ": " + object_.keyPath + ".material." + shownKey + ": " + what + " (object '" + name +
                     "')");
}

const nlohmann::json* ParamReader::find(const std::string& key) const
{
    read_.insert(key);
    const nlohmann::json& params = object_.material.params;
    const auto found = params.find(key);
    return found == params.end() ? nullptr : &*found;
}

bool ParamReader::has(const std::string& key) const
{
    return find(key) != nullptr;
}

float ParamReader::checked(const std::string& key, const nlohmann::json& value, Range range,
                           const std::string& what) const
{
    if (!value.is_number() || !range.contains(value.get<double>()))
        fail(key, "expected " + what + " in " + range.describe() + ", got " + abbreviated(value));
    return value.get<float>();
}

float ParamReader::number(const std::string& key, float fallback, Range range) const
{
    const nlohmann::json* value = find(key);
    return value ? checked(key, *value, range, "a number") : fallback;
}

int ParamReader::whole(const std::string& key, int fallback, int lo, int hi) const
{
    const nlohmann::json* value = find(key);
    if (!value) return fallback;
    const Range range{double(lo), double(hi)};
    if (!value->is_number() || !range.contains(value->get<double>()) ||
        value->get<double>() != std::floor(value->get<double>()))
        fail(key, "expected a whole number in " + range.describe() + ", got " + abbreviated(*value));
    return int(value->get<double>());
}

glm::vec3 ParamReader::rgb(const std::string& key, glm::vec3 fallback, Range range) const
{
    const nlohmann::json* value = find(key);
    if (!value) return fallback;
    if (!value->is_array() || value->size() != 3) fail(key, "expected [r, g, b], got " + abbreviated(*value));
    glm::vec3 out;
    for (int c = 0; c < 3; ++c) out[c] = checked(key, (*value)[size_t(c)], range, "[r, g, b] components");
    return out;
}

std::vector<float> ParamReader::numbers(const std::string& key, size_t count, float fallback, Range range) const
{
    std::vector<float> out(count, fallback);
    const nlohmann::json* value = find(key);
    if (!value) return out;
    if (!value->is_array()) {
        std::fill(out.begin(), out.end(), checked(key, *value, range, "numbers"));
        return out;
    }
    if (value->size() != count)
        fail(key, "expected a number or " + std::to_string(count) + " numbers, got " + std::to_string(value->size()));
    for (size_t i = 0; i < count; ++i) out[i] = checked(key, (*value)[i], range, "numbers");
    return out;
}

void ParamReader::reject_unknown() const
{
    std::string known;
    for (const std::string& key : read_) known += (known.empty() ? "" : ", ") + key;
    for (const auto& [key, value] : object_.material.params.items()) {
        if (read_.count(key) || object_.material.gltfParams.count(key)) continue;
        fail(key, "unknown key for a " + object_.material.type + " material (it reads " +
                      (known.empty() ? "no parameters" : known) + ")");
    }
}

}  // namespace medusa
