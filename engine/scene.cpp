// Scene files (JSON, format in scenes/README.md) and glTF files turned into a Scene.
// The parser is strict: unknown keys, missing required keys and wrong types are errors that name
// the file and the key path (e.g. "objects[2].material.type"). Before nlohmann parses the text,
// check_json_limits() rejects nesting deeper than 64 levels and numbers no double holds; every
// number is then checked finite and in its range before it becomes a float (scenes/README.md).
#include "scene.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "image_io.h"
#include "json_limits.h"
#include "options.h"
#include "params.h"
#include "procedural.h"
#include "texture_cache.h"

namespace medusa {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// The magnitude limits of the numbers a scene gives the GPU (scenes/README.md, "Limits").
constexpr double kMaxCoordinate = 1e6;  // positions, targets, translations, direction components
constexpr double kMaxDegrees = 1e6;     // rotation angles
constexpr double kMaxScale = 1e6;       // |scale| per axis
constexpr double kMinScale = 1e-6;
constexpr double kMaxRadiance = 1e6;  // colours and intensities
const Range kCoordinates{-kMaxCoordinate, kMaxCoordinate};
const Range kColors{0.0, kMaxRadiance};
const Range kIntensities{0.0, kMaxRadiance};
const Range kDegrees{-kMaxDegrees, kMaxDegrees};
constexpr double kMaxSequenceSeconds = 1e5;  // the sequence's length and every key time
const Range kKeyTimes{0.0, kMaxSequenceSeconds};
const Range kMorphWeights{-10.0, 10.0};

std::string join(const std::string& path, const std::string& key)
{
    return path.empty() ? key : path + "." + key;
}
std::string at(const std::string& path, size_t i)
{
    return path + "[" + std::to_string(i) + "]";
}

// A name from the file in quotes, cut short for a message.
std::string in_quotes(const std::string& text)
{
    std::string out = "'";  // (not "'" + ...: GCC 12 warns of a memcpy overlap there)
    out += shortened(text);
    out += '\'';
    return out;
}

// Seconds as a message shows them: 4, 2.5, 120000.
std::string seconds(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

std::string list(const std::vector<std::string>& items)
{
    std::string out;
    for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
    return out;
}

// A copy of `mesh` for an object whose transform M mirrors (negative determinant): every triangle
// wound the other way, so that its front face stays counter-clockwise on screen after M, and every
// tangent's bitangent sign negated, since cross(M^-T n, M t) points opposite to M b for such an M.
std::shared_ptr<MeshData> mirrored(const MeshData& mesh)
{
    auto out = std::make_shared<MeshData>(mesh);
    for (size_t i = 0; i + 2 < out->indices.size(); i += 3) std::swap(out->indices[i + 1], out->indices[i + 2]);
    for (Vertex& v : out->vertices) v.tangent.w = -v.tangent.w;
    return out;
}

std::vector<float> as_floats(const glm::vec3& v)
{
    return {v.x, v.y, v.z};
}

bool mirrors(const glm::mat4& transform)
{
    return glm::determinant(glm::mat3(transform)) < 0.0f;
}

// Gives every object whose final transform mirrors a mirrored copy of its mesh (one per mesh).
void unmirror_front_faces(std::vector<Object>& objects)
{
    std::map<const MeshData*, std::shared_ptr<MeshData>> copies;
    for (Object& o : objects) {
        if (!o.mesh || !mirrors(o.transform)) continue;
        auto& copy = copies[o.mesh.get()];
        if (!copy) copy = mirrored(*o.mesh);
        o.mesh = copy;
    }
}

bool is_finite(const glm::mat4& m)
{
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// The folders a scene path "$ASSETS/..." is looked up in, in order: MEDUSA_ASSETS, then, from
// the scene's folder, ../assets (the repository's or the install's share/medusa/assets, where
// scenes/fetch-lee-perry-smith.sh puts the head) and ../../shared/assets (a shared checkout's).
std::vector<fs::path> asset_folders(const fs::path& sceneDir)
{
    std::vector<fs::path> folders;
    if (const char* env = std::getenv("MEDUSA_ASSETS"); env && *env) folders.push_back(env);
    folders.push_back((sceneDir / ".." / "assets").lexically_normal());
    folders.push_back((sceneDir / ".." / ".." / "shared" / "assets").lexically_normal());
    return folders;
}

bool is_gltf_file(const fs::path& file)
{
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".gltf" || ext == ".glb";
}

class SceneParser {
public:
    SceneParser(fs::path file, const SceneSchema& schema)
        : file_(std::move(file)), dir_(file_.parent_path()), schema_(schema)
    {
    }

    Scene parse(const std::string& text)
    {
        Scene scene;
        scene.file = file_;
        const json root = parse_json(text);
        keys(root, "", {"shots", "sequence", "lights", "environment", "objects", "exposure"});
        const json& shots = array(root, "shots", "", true);
        if (shots.empty()) fail("shots", "needs at least one shot");
        std::set<std::string> names;
        for (size_t i = 0; i < shots.size(); ++i) {
            scene.shots.push_back(shot(shots[i], at("shots", i)));
            if (!names.insert(scene.shots.back().name).second)
                fail(at("shots", i) + ".name", "duplicate shot name " + in_quotes(scene.shots.back().name));
        }
        if (root.contains("sequence")) scene.sequence = sequence(root["sequence"], "sequence", scene.shots);
        const json& lights = array(root, "lights", "", false);
        for (size_t i = 0; i < lights.size(); ++i) scene.lights.push_back(light(lights[i], at("lights", i)));
        if (root.contains("environment")) scene.environment = environment(root["environment"], "environment");
        scene.exposure = float(number(root, "exposure", "", 1.0, Range{1e-4, 1e4}));
        const json& objects = array(root, "objects", "", false);
        names.clear();
        for (size_t i = 0; i < objects.size(); ++i) {
            const std::string path = at("objects", i);
            std::vector<Object> made = object(objects[i], path);
            if (!made.empty() && !names.insert(objects[i]["name"].get<std::string>()).second)
                fail(path + ".name", "duplicate object name " + in_quotes(objects[i]["name"].get<std::string>()));
            for (auto& o : made) scene.objects.push_back(std::move(o));
        }
        unmirror_front_faces(scene.objects);
        return scene;
    }

private:
    // --- errors and JSON access ------------------------------------------------------------

    [[noreturn]] void fail(const std::string& path, const std::string& why) const
    {
        throw InputError(file_.string() + ": " + (path.empty() ? "" : path + ": ") + why);
    }

    json parse_json(const std::string& text) const
    {
        check_json_limits(text, file_.string());
        try {
            return json::parse(text, nullptr, true, /*ignore_comments=*/true);
        } catch (const json::out_of_range& e) {
            throw InputError(file_.string() + ": " + out_of_range_detail(text, e.what()));
        } catch (const json::parse_error& e) {
            // nlohmann reports a 1-based byte offset of the last character read.
            const size_t offset = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
            const size_t line = 1 + size_t(std::count(text.begin(), text.begin() + long(offset), '\n'));
            const size_t lineStart = text.rfind('\n', offset == 0 ? 0 : offset - 1);
            const size_t column = offset == 0 ? 1 : offset - (lineStart == std::string::npos ? 0 : lineStart + 1) + 1;
            std::string detail = e.what();
            if (auto p = detail.find(": "); p != std::string::npos) detail = detail.substr(p + 2);
            throw InputError(file_.string() + ":" + std::to_string(line) + ":" + std::to_string(column) +
                             ": JSON syntax error at line " + std::to_string(line) + ", column " +
                             std::to_string(column) + ": " + detail);
        } catch (const json::exception& e) {
            throw InputError(file_.string() + ": cannot parse the JSON: " + e.what());
        }
    }

    // "<line>:<column>: number out of range: 1e400" from nlohmann's "number overflow parsing
    // '1e400'" (which has no position: the literal's first occurrence gives it).
    static std::string out_of_range_detail(const std::string& text, const std::string& what)
    {
        const size_t open = what.find('\''), close = what.rfind('\'');
        if (open == std::string::npos || close <= open) return what;
        const std::string literal = what.substr(open + 1, close - open - 1);
        const size_t offset = text.find(literal);
        return (offset == std::string::npos ? "" : line_and_column(text, offset) + ": ") +
               "number out of range: " + shortened(literal);
    }

    // Checks that `j` is an object holding only `allowed` keys.
    void keys(const json& j, const std::string& path, const std::vector<std::string>& allowed) const
    {
        if (!j.is_object()) fail(path, std::string("expected an object, got ") + j.type_name());
        for (const auto& [key, value] : j.items())
            if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
                fail(join(path, shortened(key)), "unknown key (expected one of: " + list(allowed) + ")");
    }

    const json* find(const json& j, const std::string& key, const std::string& path, bool required) const
    {
        auto it = j.find(key);
        if (it == j.end()) {
            if (required) fail(join(path, key), "missing required key");
            return nullptr;
        }
        return &*it;
    }

    const json& array(const json& j, const std::string& key, const std::string& path, bool required) const
    {
        static const json empty = json::array();
        const json* v = find(j, key, path, required);
        if (!v) return empty;
        if (!v->is_array()) fail(join(path, key), std::string("expected an array, got ") + v->type_name());
        return *v;
    }

    // A finite number in `range` (checked as written, before it becomes a float).
    double number(const json& j, const std::string& key, const std::string& path, std::optional<double> fallback,
                  Range range) const
    {
        const json* v = find(j, key, path, !fallback);
        return v ? number_value(*v, join(path, key), range) : *fallback;
    }

    double number_value(const json& v, const std::string& path, Range range) const
    {
        if (!v.is_number()) fail(path, std::string("expected a number, got ") + v.type_name());
        if (!range.contains(v.get<double>()))
            fail(path, "expected a number in " + range.describe() + ", got " + abbreviated(v));
        return v.get<double>();
    }

    // An array of 3 finite numbers, each in `range`.
    glm::vec3 vec3(const json& j, const std::string& key, const std::string& path, std::optional<glm::vec3> fallback,
                   Range range) const
    {
        const json* v = find(j, key, path, !fallback);
        return v ? vec3_value(*v, join(path, key), range) : *fallback;
    }

    glm::vec3 vec3_value(const json& v, const std::string& path, Range range) const
    {
        const auto inRange = [&](const json& e) { return e.is_number() && range.contains(e.get<double>()); };
        if (!v.is_array() || v.size() != 3 || !std::all_of(v.begin(), v.end(), inRange))
            fail(path, "expected an array of 3 numbers in " + range.describe() + ", got " + abbreviated(v));
        return glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
    }

    glm::vec3 direction(const json& j, const std::string& key, const std::string& path,
                        std::optional<glm::vec3> fallback) const
    {
        glm::vec3 d = vec3(j, key, path, fallback, kCoordinates);
        if (glm::length(d) < 1e-8f) fail(join(path, key), "direction must not be zero");
        return glm::normalize(d);
    }

    bool boolean(const json& j, const std::string& key, const std::string& path, bool fallback) const
    {
        const json* v = find(j, key, path, false);
        if (!v) return fallback;
        if (!v->is_boolean()) fail(join(path, key), std::string("expected true or false, got ") + v->type_name());
        return v->get<bool>();
    }

    std::string string(const json& j, const std::string& key, const std::string& path) const
    {
        const json* v = find(j, key, path, true);
        if (!v->is_string()) fail(join(path, key), std::string("expected a string, got ") + v->type_name());
        if (v->get<std::string>().empty()) fail(join(path, key), "must not be empty");
        return v->get<std::string>();
    }

    std::string choice(const json& j, const std::string& key, const std::string& path, const std::string& what,
                       const std::vector<std::string>& allowed) const
    {
        std::string s = string(j, key, path);
        if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
            fail(join(path, key), "unknown " + what + " " + in_quotes(s) + " (expected " + list(allowed) + ")");
        return s;
    }

    // A path relative to the scene file's directory that must name an existing file.
    fs::path existing_file(const json& j, const std::string& key, const std::string& path) const
    {
        return resolve_file(string(j, key, path), join(path, key));
    }

    // `name` relative to the scene's folder, or "$ASSETS/rest": the first asset folder's rest
    // that exists (asset_folders); fails naming every place looked at.
    fs::path resolve_file(const std::string& name, const std::string& path) const
    {
        const std::string prefix = "$ASSETS/";
        std::error_code ec;
        if (name.rfind(prefix, 0) != 0) {
            const fs::path p = dir_ / name;
            if (!fs::is_regular_file(p, ec)) fail(path, "file not found: " + p.string());
            return p;
        }
        std::string looked;
        for (const fs::path& folder : asset_folders(dir_)) {
            const fs::path p = folder / name.substr(prefix.size());
            if (fs::is_regular_file(p, ec)) return p;
            looked += (looked.empty() ? "" : ", ") + p.string();
        }
        fail(path, "file not found: " + name + " (looked at " + looked +
                       "; MEDUSA_ASSETS names another asset folder, scenes/README.md says how to get the files)");
    }

    // --- sections ----------------------------------------------------------------------------

    Shot shot(const json& j, const std::string& path) const
    {
        keys(j, path, with_shot_options({"name", "position", "target", "fov"}));
        Shot s;
        s.name = string(j, "name", path);
        s.position = vec3(j, "position", path, std::nullopt, kCoordinates);
        s.target = vec3(j, "target", path, std::nullopt, kCoordinates);
        if (glm::length(s.target - s.position) < 1e-6f) fail(join(path, "target"), "must differ from position");
        s.fovYDegrees = float(number(j, "fov", path, 40.0, Range{1e-3, 179.0}));
        s.options = shot_options(j, path);
        return s;
    }

    // `keys` and the keys of the options a shot may set (SceneSchema::shotOptions).
    std::vector<std::string> with_shot_options(std::vector<std::string> keys) const
    {
        for (const Option* option : schema_.shotOptions) keys.push_back(option->shotKey);
        return keys;
    }

    // The shot options `j` sets, each checked by its option.
    json shot_options(const json& j, const std::string& path) const
    {
        json options = json::object();
        for (const Option* option : schema_.shotOptions) {
            if (!j.contains(option->shotKey)) continue;
            const std::string key = join(path, option->shotKey);
            try {
                option_value_from_json(*option, j[option->shotKey], key);
            } catch (const InputError& e) {
                fail("", e.what());
            }
            options[option->shotKey] = j[option->shotKey];
        }
        return options;
    }

    // --- the sequence ------------------------------------------------------------------------

    Sequence sequence(const json& j, const std::string& path, const std::vector<Shot>& stills) const
    {
        keys(j, path, {"shots"});
        const std::string shotsPath = join(path, "shots");
        const json& shots = array(j, "shots", path, true);
        if (shots.empty()) fail(shotsPath, "needs at least one shot");
        Sequence out;
        std::set<std::string> names;
        for (size_t i = 0; i < shots.size(); ++i) {
            const std::string shotPath = at(shotsPath, i);
            const SequenceShot* previous = out.empty() ? nullptr : &out.shots.back();
            SequenceShot shot = sequence_shot(shots[i], shotPath, stills, previous);
            out.shots.push_back(std::move(shot));
            if (!names.insert(out.shots.back().name).second)
                fail(shotPath + ".name", "duplicate sequence shot name " + in_quotes(out.shots.back().name));
            if (out.duration() > kMaxSequenceSeconds)
                fail(shotPath + ".duration", "the sequence would last " + seconds(out.duration()) +
                                                 " s, more than the limit of " + seconds(kMaxSequenceSeconds) + " s");
        }
        return out;
    }

    SequenceShot sequence_shot(const json& j, const std::string& path, const std::vector<Shot>& stills,
                               const SequenceShot* previous) const
    {
        keys(j, path, with_shot_options({"name", "start", "duration", "keys"}));
        SequenceShot s;
        s.name = string(j, "name", path);
        s.start = previous ? previous->start + previous->duration : 0.0;
        if (j.contains("start")) check_start(number(j, "start", path, std::nullopt, kKeyTimes), s, previous, path);
        s.duration = duration(j, path);
        s.keys = camera_keys(j, path, s.duration, stills);
        s.options = shot_options(j, path);
        return s;
    }

    // A shot's "start", when given, must be where the previous one ends (0 for the first).
    void check_start(double start, const SequenceShot& shot, const SequenceShot* previous,
                     const std::string& path) const
    {
        if (std::abs(start - shot.start) <= 1e-6 * std::max(1.0, shot.start)) return;
        const std::string key = join(path, "start");
        if (!previous) fail(key, "the first shot starts at 0, got " + seconds(start));
        const std::string ends = " (which ends at " + seconds(shot.start) + ")";
        if (start < shot.start) fail(key, "overlaps shot " + in_quotes(previous->name) + ends);
        fail(key, "leaves a gap after shot " + in_quotes(previous->name) + ends);
    }

    double duration(const json& j, const std::string& path) const
    {
        const double d = number(j, "duration", path, std::nullopt, Range{});
        if (!(d > 0.0)) fail(join(path, "duration"), "negative or zero duration: " + abbreviated(j["duration"]));
        if (d > kMaxSequenceSeconds)
            fail(join(path, "duration"), "expected at most " + seconds(kMaxSequenceSeconds) + " s, got " + seconds(d));
        return d;
    }

    std::vector<CameraKey> camera_keys(const json& j, const std::string& path, double duration,
                                       const std::vector<Shot>& stills) const
    {
        const std::string keysPath = join(path, "keys");
        const json& list = array(j, "keys", path, true);
        if (list.empty()) fail(keysPath, "needs at least one key");
        std::vector<CameraKey> keys;
        for (size_t i = 0; i < list.size(); ++i) {
            keys.push_back(camera_key(list[i], at(keysPath, i), duration, stills));
            if (i > 0 && !(keys[i].time > keys[i - 1].time))
                fail(at(keysPath, i) + ".time", "key times must increase strictly: " + seconds(keys[i].time) +
                                                    " after " + seconds(keys[i - 1].time));
        }
        return keys;
    }

    // {"time": t, "shot": still shot name} or {"time": t, "position": p, "target": q, "fov": f}.
    CameraKey camera_key(const json& j, const std::string& path, double duration, const std::vector<Shot>& stills) const
    {
        keys(j, path, {"time", "shot", "position", "target", "fov"});
        CameraKey key;
        key.time = number(j, "time", path, std::nullopt, kKeyTimes);
        if (key.time > duration)
            fail(join(path, "time"),
                 "key time " + seconds(key.time) + " is past the end of the shot (duration " + seconds(duration) + ")");
        if (j.contains("shot")) {
            if (j.contains("position") || j.contains("target") || j.contains("fov"))
                fail(path, "give either 'shot' or 'position' and 'target' (with an optional 'fov'), not both");
            const Shot& still = still_shot(j, path, stills);
            key.position = still.position;
            key.target = still.target;
            key.fovYDegrees = still.fovYDegrees;
            return key;
        }
        key.position = vec3(j, "position", path, std::nullopt, kCoordinates);
        key.target = vec3(j, "target", path, std::nullopt, kCoordinates);
        if (glm::length(key.target - key.position) < 1e-6f) fail(join(path, "target"), "must differ from position");
        key.fovYDegrees = float(number(j, "fov", path, 40.0, Range{1e-3, 179.0}));
        return key;
    }

    const Shot& still_shot(const json& j, const std::string& path, const std::vector<Shot>& stills) const
    {
        const std::string name = string(j, "shot", path);
        std::vector<std::string> names;
        for (const Shot& still : stills) {
            if (still.name == name) return still;
            names.push_back(in_quotes(still.name));
        }
        fail(join(path, "shot"), "unknown still shot " + in_quotes(name) + " (shots: " + list(names) + ")");
    }

    Light light(const json& j, const std::string& path) const
    {
        if (!j.is_object()) fail(path, std::string("expected an object, got ") + j.type_name());
        Light l;
        const std::string type = choice(j, "type", path, "light type", {"directional", "spot"});
        if (type == "directional") {
            keys(j, path, {"type", "direction", "color", "intensity", "shadow"});
        } else {
            keys(j, path, {"type", "position", "direction", "cone", "color", "intensity", "shadow"});
            l.type = LightType::Spot;
            l.position = vec3(j, "position", path, std::nullopt, kCoordinates);
            l.coneDegrees = float(number(j, "cone", path, 30.0, Range{0.01, 89.9}));
        }
        l.direction = direction(j, "direction", path, std::nullopt);
        l.color = vec3(j, "color", path, glm::vec3(1.0f), kColors);
        l.intensity = float(number(j, "intensity", path, 3.0, kIntensities));
        l.castsShadow = boolean(j, "shadow", path, false);
        return l;
    }

    Environment environment(const json& j, const std::string& path)
    {
        if (!j.is_object()) fail(path, std::string("expected an object, got ") + j.type_name());
        Environment e;
        const std::string type = choice(j, "type", path, "environment type", {"sky", "cube", "equirect"});
        if (type == "sky") {
            keys(j, path, {"type", "zenith", "horizon", "ground", "sunDirection", "sunIntensity", "intensity"});
            e.zenithColor = vec3(j, "zenith", path, e.zenithColor, kColors);
            e.horizonColor = vec3(j, "horizon", path, e.horizonColor, kColors);
            e.groundColor = vec3(j, "ground", path, e.groundColor, kColors);
            e.sunDirection = direction(j, "sunDirection", path, e.sunDirection);
            e.sunIntensity = float(number(j, "sunIntensity", path, e.sunIntensity, kIntensities));
        } else if (type == "cube") {
            keys(j, path, {"type", "faces", "intensity"});
            e.kind = EnvironmentKind::CubeFaces;
            const json& faces = array(j, "faces", path, true);
            if (faces.size() != 6)
                fail(join(path, "faces"),
                     "expected 6 images (+X, -X, +Y, -Y, +Z, -Z), got " + std::to_string(faces.size()));
            for (size_t i = 0; i < 6; ++i) e.faces[i] = image_file(faces[i], at(join(path, "faces"), i), true);
        } else {
            keys(j, path, {"type", "image", "intensity"});
            e.kind = EnvironmentKind::Equirect;
            e.equirect = image_file(*find(j, "image", path, true), join(path, "image"), true);
        }
        e.intensity = float(number(j, "intensity", path, 1.0, kIntensities));
        return e;
    }

    std::vector<Object> object(const json& j, const std::string& path)
    {
        keys(j, path, {"name", "mesh", "transform", "castsShadow", "material", "animation"});
        const std::string name = string(j, "name", path);
        const ObjectAnimation rest =
            j.contains("transform") ? parse_transform(j["transform"], join(path, "transform")) : ObjectAnimation{};
        const glm::mat4 transform = rest.scene_matrix(0.0);
        const bool castsShadow = boolean(j, "castsShadow", path, true);
        const std::string meshPath = join(path, "mesh");
        const json& mesh = *find(j, "mesh", path, true);
        keys(mesh, meshPath, {"generator", "params", "gltf"});

        std::vector<Object> objects;
        if (mesh.contains("gltf")) {
            if (mesh.contains("generator") || mesh.contains("params"))
                fail(meshPath, "give either 'gltf' or 'generator' (with optional 'params'), not both");
            const fs::path file = existing_file(mesh, "gltf", meshPath);
            auto& cached = gltfs_[file.string()];
            if (cached.empty()) cached = nested(join(meshPath, "gltf"), [&] { return load_gltf(file); });
            for (Object o : cached) {
                o.name = name + "/" + o.name;
                o.transform = transform * o.transform;
                objects.push_back(std::move(o));
            }
        } else {
            const std::string generator = string(mesh, "generator", meshPath);
            const json params = mesh.contains("params") ? mesh["params"] : json::object();
            auto& cached = meshes_[generator + "|" + params.dump()];
            if (!cached) cached = generate_mesh(generator, params, file_.string() + ": " + meshPath);
            Object o;
            o.name = name;
            o.mesh = cached;
            o.transform = transform;
            objects.push_back(std::move(o));
        }
        for (Object& o : objects) {
            if (!is_finite(o.transform))
                fail(join(path, "transform"),
                     "times the glTF node's transform of " + in_quotes(o.name) + " is not finite");
            o.keyPath = path;
            o.castsShadow = castsShadow;
            if (j.contains("material"))
                o.material = material(j["material"], join(path, "material"), o.material, mesh.contains("gltf"));
            validate_material(o);
        }
        animate(objects, j, path, rest);
        return objects;
    }

    // --- animation ---------------------------------------------------------------------------

    // Puts the scene's rest transform `rest` and the object's "animation" keys in front of each
    // object's glTF node chain and clip (if it has one). An object with neither keys nor a glTF
    // animation keeps no animation.
    void animate(std::vector<Object>& objects, const json& j, const std::string& path,
                 const ObjectAnimation& rest) const
    {
        const std::string animationPath = join(path, "animation");
        const json* animated = find(j, "animation", path, false);
        ObjectAnimation scene = rest;
        if (animated) scene_tracks(*animated, animationPath, scene);
        for (Object& o : objects) {
            if (!animated && !o.animation) continue;
            auto animation = std::make_shared<ObjectAnimation>(o.animation ? *o.animation : ObjectAnimation{});
            animation->translation = scene.translation;
            animation->rotationDegrees = scene.rotationDegrees;
            animation->scale = scene.scale;
            animation->translationTrack = scene.translationTrack;
            animation->rotationTrack = scene.rotationTrack;
            animation->scaleTrack = scene.scaleTrack;
            if (animated && animated->contains("weights"))
                animation->weightsTrack = weights_track((*animated)["weights"], join(animationPath, "weights"), o);
            o.animation = std::move(animation);
        }
    }

    void scene_tracks(const json& j, const std::string& path, ObjectAnimation& animation) const
    {
        keys(j, path, {"translation", "rotation", "scale", "weights"});
        const auto vec3_key = [this](Range range) {
            return [this, range](const json& v, const std::string& p) { return as_floats(vec3_value(v, p, range)); };
        };
        if (j.contains("translation"))
            animation.translationTrack = track(j["translation"], join(path, "translation"), 3, vec3_key(kCoordinates));
        if (j.contains("rotation"))
            animation.rotationTrack = track(j["rotation"], join(path, "rotation"), 3, vec3_key(kDegrees));
        if (!j.contains("scale")) return;
        if (glm::any(glm::lessThan(animation.scale, glm::vec3(0.0f))))
            fail(join(path, "scale"), "cannot animate the scale of a mirroring transform (a negative scale factor)");
        animation.scaleTrack = track(j["scale"], join(path, "scale"), 3, [this](const json& v, const std::string& p) {
            return as_floats(scale_value(v, p, Range{kMinScale, kMaxScale}));
        });
    }

    using KeyValue = std::function<std::vector<float>(const json& value, const std::string& path)>;

    // {"keys": [[time, value], ...], "interpolation": "linear" | "smooth" | "step"}, each value
    // `width` floats read by `value`.
    Track track(const json& j, const std::string& path, int width, const KeyValue& value) const
    {
        keys(j, path, {"keys", "interpolation"});
        Track track;
        track.width = width;
        track.interpolation = interpolation(j, path);
        const std::string keysPath = join(path, "keys");
        const json& list = array(j, "keys", path, true);
        if (list.empty()) fail(keysPath, "needs at least one key");
        for (size_t i = 0; i < list.size(); ++i) {
            const std::string keyPath = at(keysPath, i);
            if (!list[i].is_array() || list[i].size() != 2)
                fail(keyPath, "expected [time, value], got " + abbreviated(list[i]));
            const float time = float(number_value(list[i][0], keyPath + "[0]", kKeyTimes));
            if (i > 0 && !(time > track.times.back()))
                fail(keyPath + "[0]", "key times must increase strictly: " + abbreviated(list[i][0]) + " after " +
                                          abbreviated(list[i - 1][0]));
            track.times.push_back(time);
            const std::vector<float> v = value(list[i][1], keyPath + "[1]");
            track.values.insert(track.values.end(), v.begin(), v.end());
        }
        return track;
    }

    Interpolation interpolation(const json& j, const std::string& path) const
    {
        if (!j.contains("interpolation")) return Interpolation::Linear;
        const std::string name = choice(j, "interpolation", path, "interpolation", {"linear", "smooth", "step"});
        return name == "smooth" ? Interpolation::Smooth : name == "step" ? Interpolation::Step : Interpolation::Linear;
    }

    // Keys of {"targetName": weight, ...}: one value per morph target of the object's mesh, the
    // mesh's default weight for a target a key leaves out.
    Track weights_track(const json& j, const std::string& path, const Object& object) const
    {
        if (!object.mesh || object.mesh->targets.empty())
            fail(path, "mesh has no morph targets (object " + in_quotes(object.name) + ")");
        const MeshData& mesh = *object.mesh;
        std::vector<float> defaults(mesh.targets.size(), 0.0f);
        std::copy_n(mesh.defaultWeights.begin(), std::min(defaults.size(), mesh.defaultWeights.size()),
                    defaults.begin());
        const auto value = [&](const json& v, const std::string& p) {
            if (!v.is_object())
                fail(p, std::string("expected an object of morph target weights, got ") + v.type_name());
            std::vector<float> weights = defaults;
            for (const auto& [name, weight] : v.items()) {
                const std::string key = join(p, shortened(name));
                weights[target_index(mesh, name, key, object.name)] = float(number_value(weight, key, kMorphWeights));
            }
            return weights;
        };
        return track(j, path, int(defaults.size()), value);
    }

    size_t target_index(const MeshData& mesh, const std::string& name, const std::string& path,
                        const std::string& objectName) const
    {
        std::vector<std::string> names;
        for (size_t k = 0; k < mesh.targets.size(); ++k) {
            if (mesh.targets[k].name == name) return k;
            names.push_back(in_quotes(mesh.targets[k].name));
        }
        fail(path, "unknown morph target " + in_quotes(name) + " (the mesh of " + in_quotes(objectName) +
                       " has: " + list(names) + ")");
    }

    // The technique's reader of the object's material parameters (its errors name this file).
    void validate_material(const Object& object) const
    {
        for (const MaterialSchema& material : schema_.materials)
            if (material.type == object.material.type && material.validate)
                material.validate(ParamReader(file_.string(), object));
    }

    // The rest values of T * Rz * Ry * Rx * S (ObjectAnimation::scene_matrix): scaled, rotated
    // about X, then Y, then Z (degrees), then translated. Negative scale factors mirror.
    ObjectAnimation parse_transform(const json& j, const std::string& path) const
    {
        keys(j, path, {"translation", "rotation", "scale"});
        ObjectAnimation rest;
        rest.translation = vec3(j, "translation", path, glm::vec3(0.0f), kCoordinates);
        rest.rotationDegrees = vec3(j, "rotation", path, glm::vec3(0.0f), kDegrees);
        if (j.contains("scale"))
            rest.scale = scale_value(j["scale"], join(path, "scale"), Range{-kMaxScale, kMaxScale});
        return rest;
    }

    // A number or [sx, sy, sz] in `range`, each with a magnitude of at least kMinScale.
    glm::vec3 scale_value(const json& v, const std::string& path, Range range) const
    {
        const glm::vec3 s = v.is_number() ? glm::vec3(float(number_value(v, path, range))) : vec3_value(v, path, range);
        if (glm::any(glm::lessThan(glm::abs(s), glm::vec3(float(kMinScale)))))
            fail(path, "expected magnitudes in [1e-06, 1e+06] (not zero), got " + abbreviated(v));
        return s;
    }

    // `base` is the glTF's material (`fromGltf`) or the default; the scene's keys override it. A
    // scene that gives its own base colour texture also drops the glTF's baseColorFactor (unless
    // it gives a baseColor): the factor belongs to the glTF's texture, not to the scene's.
    Material material(const json& j, const std::string& path, Material base, bool fromGltf)
    {
        if (!j.is_object()) fail(path, std::string("expected an object, got ") + j.type_name());
        static const std::vector<std::string> common = {
            "type", "baseColor", "roughness", "specular", "baseColorTexture", "normalTexture", "displacement"};
        Material m = std::move(base);
        std::vector<std::string> types;
        for (const MaterialSchema& material : schema_.materials) types.push_back(material.type);
        m.type = choice(j, "type", path, "material type", types);
        if (fromGltf && j.contains("baseColorTexture")) m.baseColor = glm::vec3(1.0f);
        m.baseColor = vec3(j, "baseColor", path, m.baseColor, kColors);
        m.roughness = float(number(j, "roughness", path, m.roughness, Range{0.0, 1.0}));
        m.specular = float(number(j, "specular", path, m.specular, Range{0.0, 1.0}));
        if (j.contains("baseColorTexture"))
            m.baseColorTexture = texture(j["baseColorTexture"], join(path, "baseColorTexture"), TextureUse::Color);
        if (j.contains("normalTexture"))
            m.normalTexture = texture(j["normalTexture"], join(path, "normalTexture"), TextureUse::Normal);
        if (j.contains("displacement")) {
            const json& list = array(j, "displacement", path, true);
            m.displacementTextures.clear();
            for (size_t i = 0; i < list.size(); ++i)
                m.displacementTextures.push_back(
                    texture(list[i], at(join(path, "displacement"), i), TextureUse::Height));
        }
        // The glTF's own parameters (KHR ior, volume) stay unless the scene gives the same key.
        for (const auto& [key, value] : j.items()) {
            if (std::find(common.begin(), common.end(), key) != common.end()) continue;
            m.params[key] = value;
            m.gltfParams.erase(key);
        }
        if (j.contains("roughness")) m.params["roughness"] = j["roughness"];  // techniques read it too
        return m;
    }

    // What a texture slot holds: how its file is decoded and what flipping it means.
    enum class TextureUse { Color, Normal, Height };

    // A file name (relative to the scene), {"file": name, "flipY": bool} or
    // {"generator": name, "params": {...}}. flipY reverses the rows of a file authored for a
    // bottom-left UV origin (and negates a normal map's green channel with them).
    std::shared_ptr<ImageData> texture(const json& j, const std::string& path, TextureUse use)
    {
        const bool srgb = use == TextureUse::Color;
        std::shared_ptr<ImageData> image;
        std::string key;
        if (j.is_string() || (j.is_object() && j.contains("file"))) {
            const json& name = j.is_string() ? j : j["file"];
            if (j.is_object()) keys(j, path, {"file", "flipY"});
            image = image_file(name, j.is_string() ? path : join(path, "file"), srgb);
            key = "file|" + image->name + "|" + std::to_string(srgb);
            if (j.is_object() && boolean(j, "flipY", path, false)) image = flipped(image, key, use);
        } else if (j.is_object()) {
            keys(j, path, {"generator", "params"});
            const std::string generator = string(j, "generator", path);
            const json params = j.contains("params") ? j["params"] : json::object();
            key = "gen|" + generator + "|" + params.dump();
            auto& cached = textures_[key];
            if (!cached) cached = cached_texture(generator, params, file_.string() + ": " + path);
            image = cached;
        } else {
            fail(path,
                 std::string("expected a file name, {\"file\": ...} or {\"generator\": ...}, got ") + j.type_name());
        }
        if (use != TextureUse::Height || image->channels == 1) return image;
        auto& single = textures_[key + "|first-channel"];
        if (!single) {
            single = std::make_shared<ImageData>(*image);
            single->channels = 1;
            single->pixels.resize(size_t(image->width) * size_t(image->height));
            for (size_t i = 0; i < single->pixels.size(); ++i)
                single->pixels[i] = image->pixels[i * size_t(image->channels)];
        }
        return single;
    }

    // The image upside down, once per file and use; `key` becomes the flipped image's key.
    std::shared_ptr<ImageData> flipped(const std::shared_ptr<ImageData>& image, std::string& key, TextureUse use)
    {
        key += use == TextureUse::Normal ? "|flipY-normal" : "|flipY";
        auto& cached = textures_[key];
        if (!cached) cached = std::make_shared<ImageData>(flipped_vertically(*image, use == TextureUse::Normal));
        return cached;
    }

    std::shared_ptr<ImageData> image_file(const json& j, const std::string& path, bool srgb)
    {
        if (!j.is_string()) fail(path, std::string("expected a file name, got ") + j.type_name());
        const fs::path file = resolve_file(j.get<std::string>(), path);
        auto& cached = images_[{file.string(), srgb}];
        if (!cached) cached = nested(path, [&] { return load_image(file, srgb); });
        return cached;
    }

    // Runs a loader of another file; its error (which names that file) gets our key path in front.
    template <typename F>
    auto nested(const std::string& path, F&& load) const -> decltype(load())
    {
        try {
            return load();
        } catch (const InputError& e) {
            fail(path, e.what());
        }
    }

    fs::path file_, dir_;
    const SceneSchema& schema_;
    std::map<std::string, std::shared_ptr<MeshData>> meshes_;
    std::map<std::string, std::shared_ptr<ImageData>> textures_;
    std::map<std::pair<std::string, bool>, std::shared_ptr<ImageData>> images_;
    std::map<std::string, std::vector<Object>> gltfs_;
};

// A glTF file on its own: framed by one shot, lit by a key light from the upper front left.
Scene scene_from_gltf(const fs::path& file)
{
    Scene scene;
    scene.file = file;
    scene.objects = load_gltf(file);
    unmirror_front_faces(scene.objects);
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const Object& o : scene.objects) {
        Sphere s = world_bounding_sphere(o);
        lo = glm::min(lo, s.center - s.radius);
        hi = glm::max(hi, s.center + s.radius);
    }
    Sphere all{glm::vec3(0.0f), 1.0f};
    if (!scene.objects.empty()) {
        all.center = 0.5f * (lo + hi);
        all.radius = 0.0f;
        for (const Object& o : scene.objects) {
            Sphere s = world_bounding_sphere(o);
            all.radius = std::max(all.radius, glm::length(s.center - all.center) + s.radius);
        }
        all.radius = std::max(all.radius, 1e-4f);
    }
    Shot shot;
    shot.name = "default";
    shot.fovYDegrees = 30.0f;
    shot.target = all.center;
    shot.position = all.center + glm::vec3(0.0f, 0.0f, all.radius / std::sin(glm::radians(15.0f)));
    scene.shots.push_back(shot);
    Light key;
    key.type = LightType::Directional;
    key.direction = glm::normalize(glm::vec3(1.0f, -1.0f, -1.0f));  // travels from (-1, 1, 1)
    key.castsShadow = true;
    scene.lights.push_back(key);
    return scene;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::filesystem::path& file, const SceneSchema& schema)
{
    return SceneParser(file, schema).parse(text);
}

Scene load_scene(const std::filesystem::path& file, const SceneSchema& schema)
{
    if (is_gltf_file(file)) return scene_from_gltf(file);
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": scene file not found");
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in && !in.eof()) throw InputError(file.string() + ": cannot read scene file");
    return parse_scene(text.str(), file, schema);
}

size_t find_shot(const Scene& scene, const std::string& nameOrIndex)
{
    for (size_t i = 0; i < scene.shots.size(); ++i)
        if (scene.shots[i].name == nameOrIndex) return i;
    if (!nameOrIndex.empty() && nameOrIndex.size() < 10 &&
        std::all_of(nameOrIndex.begin(), nameOrIndex.end(), [](unsigned char c) { return std::isdigit(c); })) {
        size_t index = std::stoul(nameOrIndex);
        if (index < scene.shots.size()) return index;
    }
    std::vector<std::string> names;
    for (const Shot& s : scene.shots) names.push_back("'" + s.name + "'");
    throw InputError(scene.file.string() + ": no shot '" + nameOrIndex + "' (shots: " + list(names) +
                     "; or an index 0.." + std::to_string(scene.shots.empty() ? 0 : scene.shots.size() - 1) + ")");
}

namespace {

// The sphere around the mesh's rest bounds, their half-diagonal grown by `grow`, under `transform`.
Sphere bounding_sphere(const MeshData* mesh, const glm::mat4& transform, float grow)
{
    if (!mesh) return {glm::vec3(transform[3]), 0.0f};
    const glm::vec3 centre = 0.5f * (mesh->boundsMin + mesh->boundsMax);
    const float halfDiagonal = 0.5f * glm::length(mesh->boundsMax - mesh->boundsMin) + grow;
    const float scale = std::max({glm::length(glm::vec3(transform[0])), glm::length(glm::vec3(transform[1])),
                                  glm::length(glm::vec3(transform[2]))});
    return {glm::vec3(transform * glm::vec4(centre, 1.0f)), halfDiagonal * scale};
}

}  // namespace

std::vector<float> largest_offsets(const MeshData& mesh)
{
    std::vector<float> largest;
    for (const MorphTarget& target : mesh.targets) {
        largest.push_back(0.0f);
        for (const glm::vec3& offset : target.positions) largest.back() = std::max(largest.back(), glm::length(offset));
    }
    return largest;
}

Sphere world_bounding_sphere(const Object& object)
{
    return bounding_sphere(object.mesh.get(), object.transform, 0.0f);
}

Sphere posed_bounding_sphere(const Object& object, const ObjectPose& pose)
{
    return posed_bounding_sphere(object, pose, object.mesh ? largest_offsets(*object.mesh) : std::vector<float>{});
}

Sphere posed_bounding_sphere(const Object& object, const ObjectPose& pose, const std::vector<float>& largestOffsets)
{
    float grow = 0.0f;
    for (size_t k = 0; k < std::min(pose.weights.size(), largestOffsets.size()); ++k)
        grow += std::abs(pose.weights[k]) * largestOffsets[k];
    return bounding_sphere(object.mesh.get(), pose.transform, grow);
}

}  // namespace medusa
