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
    if (!std::isfinite(value)) return false;
    const bool aboveLo = openLo ? value > lo : value >= lo;
    const bool belowHi = openHi ? value < hi : value <= hi;
    return aboveLo && belowHi;
}

std::string Range::describe() const
{
    return std::string(openLo ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (openHi ? ")" : "]");
}

std::string abbreviated(const nlohmann::json& value, size_t limit)
{
    const std::string text = value.dump();
    if (text.size() <= limit) return text;
    return text.substr(0, limit) + "... (" + std::to_string(text.size() - limit) + " more characters)";
}

ParamReader::ParamReader(const std::string& file, const Object& object) : file_(file), object_(object) {}

void ParamReader::fail(const std::string& key, const std::string& what) const
{
    if (object_.keyPath.empty())
        throw InputError(file_ + ": object '" + object_.name + "': material." + key + ": " + what);
    throw InputError(file_ + ": " + object_.keyPath + ".material." + key + ": " + what + " (object '" + object_.name +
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
    const float n = checked(key, *value, Range{double(lo), double(hi)}, "a whole number");
    if (n != std::floor(n)) fail(key, "expected a whole number, got " + abbreviated(*value));
    return int(n);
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
