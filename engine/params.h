// The one reader of a material's technique parameters (Material::params). Every technique reads
// its keys through it, so every problem is reported in one format, the scene parser's key path
// with the object's name (which a glTF may have given):
//   <scene file>: objects[2].material.<key>: expected <what>, got <value> (object '<name>')
// or, for an object built in code rather than read from a scene file:
//   <scene file>: object '<name>': material.<key>: expected <what>, got <value>
// It remembers which keys were read; reject_unknown() then turns any other key written in the
// scene into an error (keys a glTF file brought and the technique does not use are ignored).
#pragma once

#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "scene.h"

namespace medusa {

// No number read through a Range (material parameters, scene numbers) exceeds this magnitude.
constexpr double kMaxParameterMagnitude = 1e9;

// An interval of finite numbers of at most kMaxParameterMagnitude; open ends exclude the bound.
struct Range {
    double lo = -kMaxParameterMagnitude, hi = kMaxParameterMagnitude;
    bool openLo = false, openHi = false;
    bool contains(double value) const;
    std::string describe() const;  // "[0, 1]", "(0, 1e+09]"
};

class ParamReader {
public:
    // `file` names the scene in messages.
    ParamReader(const std::string& file, const Object& object);

    const Object& object() const { return object_; }
    bool has(const std::string& key) const;
    float number(const std::string& key, float fallback, Range range) const;
    // An integral number (3 or 3.0) in [lo, hi].
    int whole(const std::string& key, int fallback, int lo, int hi) const;
    glm::vec3 rgb(const std::string& key, glm::vec3 fallback, Range range) const;
    // A number (used for every entry) or an array of exactly `count` numbers.
    std::vector<float> numbers(const std::string& key, size_t count, float fallback, Range range) const;

    // Throws for a key written in the scene that nothing read.
    void reject_unknown() const;
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;

private:
    const nlohmann::json* find(const std::string& key) const;
    float checked(const std::string& key, const nlohmann::json& value, Range range, const std::string& what) const;

    std::string file_;
    const Object& object_;
    mutable std::set<std::string> read_;
};

// The JSON text of `value`, cut to about `limit` characters ("[1, 2, 3, ... (4000 more)]"), in
// work bounded by `limit`: no whole dump of a long array or string is made first.
std::string abbreviated(const nlohmann::json& value, size_t limit = 40);

// `text` (a name or key from a file) cut to `limit` characters, "..." marking the cut.
std::string shortened(const std::string& text, size_t limit = 40);

}  // namespace medusa
