// The technique interface's generic parts: option values and their layering, the one parameter
// reader and its message format, and the scene schema the registry gives the parser.
#include <doctest/doctest.h>

#include "test_util.h"

#include "engine/options.h"
#include "engine/params.h"
#include "engine/technique.h"
#include "passes/bump/bump.h"
#include "passes/crystal/crystal.h"
#include "passes/registry.h"
#include "passes/skin/skin.h"

using namespace medusa;
using namespace medusa::test;

namespace {

std::string scene_with(const std::string& shotExtra, const std::string& material)
{
    return R"({"shots": [{"name": "a", "position": [0, 0, 5], "target": [0, 0, 0])" + shotExtra +
           R"(}], "objects": [{"name": "ball", "mesh": {"generator": "sphere"}, "material": )" + material + "}]}";
}

Scene parse(const std::string& text)
{
    return parse_scene(text, "t.json", scene_schema(technique_registry()));
}

}  // namespace

TEST_CASE("options: values are normalized, checked and described")
{
    std::string why;
    CHECK(fresnel_option().normalize("Exact", why) == "exact");
    CHECK_FALSE(fresnel_option().normalize("fresh", why));
    CHECK(contains(why, "one of schlick, exact"));
    const Option& scale = detail_scale_option();
    CHECK(scale.normalize("AUTO", why) == "auto");
    CHECK(scale.normalize("0.5", why) == "0.5");
    CHECK_FALSE(scale.normalize("0", why));  // the interval is open at 0
    CHECK_FALSE(scale.normalize("1.5", why));
    CHECK_FALSE(scale.normalize("0.5x", why));
    CHECK(contains(why, "in (0, 1] or auto"));
    CHECK(scale.value_syntax() == "auto|(0, 1]");
    CHECK(seam_mask_option().normalize("Off", why) == "off");
    CHECK_FALSE(seam_mask_option().normalize("maybe", why));
}

TEST_CASE("options: default under the shot under an explicit value")
{
    OptionValues values(all_options(technique_registry()));
    const Option& scale = detail_scale_option();
    CHECK_FALSE(values.scale(scale));  // default: auto
    CHECK(values.choice(bump_form_option()) == 0);
    values.set_from_shot({{"skinDetailScale", 0.25}});
    CHECK(values.scale(scale) == 0.25f);
    values.set_from_shot(nlohmann::json::object());  // a shot without it: back to the default
    CHECK_FALSE(values.scale(scale));
    values.set(scale, "0.75");
    CHECK(values.is_explicit(scale));
    values.set_from_shot({{"skinDetailScale", 0.25}});
    CHECK(values.scale(scale) == 0.75f);
    values.set(bump_form_option(), "normal-map");
    CHECK(bump_form(values) == BumpForm::NormalMap);
    CHECK_THROWS_WITH_AS(values.set(fresnel_option(), "glass"), doctest::Contains("--fresnel"), InputError);
    values.set(seam_mask_option(), "off");
    CHECK_FALSE(values.toggle(seam_mask_option()));
}

TEST_CASE("options: every registered option has a unique name, a valid default and valid sweep values")
{
    std::string why;
    for (const Option* option : all_options(technique_registry())) {
        CAPTURE(option->name);
        CHECK(option->normalize(option->defaultValue, why) == option->defaultValue);
        for (const std::string& value : option->sweep.values) CHECK(option->normalize(value, why));
        for (const std::string& group : option->sweep.groups)
            CHECK(technique_of_group(technique_registry(), group) != nullptr);
    }
    const TechniqueInfo twice{.name = "twice", .options = {&fresnel_option()}};
    CHECK_THROWS_AS(all_options({&crystal_technique(), &twice}), std::logic_error);
}

TEST_CASE("params: one message format names the file, the key path, the object and what was expected")
{
    const std::string msg = message_of([] { parse(scene_with("", R"({"type": "crystal", "ior": 9})")); });
    CHECK(contains(msg, "t.json: objects[0].material.ior: expected a number in [1.0001, 4], got 9 (object 'ball')"));
    // Unknown keys of every material are errors, naming what the material reads.
    for (const char* type : {"standard", "skin", "boa", "crystal"}) {
        CAPTURE(type);
        const std::string unknown =
            message_of([&] { parse(scene_with("", std::string(R"({"type": ")") + type + R"(", "mmPerUnitt": 1})")); });
        CHECK(contains(unknown, "objects[0].material.mmPerUnitt: unknown key for a " + std::string(type)));
    }
    // Long values are cut short.
    std::string many = "[";
    for (int i = 0; i < 1000; ++i) many += (i ? ", " : "") + std::to_string(i);
    const std::string longValue =
        message_of([&] { parse(scene_with("", R"({"type": "skin", "mixRatio": )" + many + "]}")); });
    CHECK(contains(longValue, "more)]"));
    CHECK(longValue.size() < 300);
    // A valid material parses.
    CHECK_NOTHROW(parse(scene_with("", R"({"type": "skin", "mmPerUnit": 1000, "bumpHeight": 0.001})")));
}

TEST_CASE("params: keys a glTF brought are ignored by techniques that do not read them")
{
    Object object;
    object.name = "gem";
    object.material.type = kStandardMaterial;
    object.material.params["ior"] = 1.5;
    object.material.gltfParams.insert("ior");
    const ParamReader reader("g.json", object);
    CHECK_NOTHROW(reader.reject_unknown());
    object.material.gltfParams.clear();  // the same key written in the scene
    CHECK_THROWS_WITH_AS(reader.reject_unknown(), doctest::Contains("'gem': material.ior: unknown key"), InputError);
}

TEST_CASE("schema: the registry's material types and shot options reach the parser")
{
    const SceneSchema schema = scene_schema(technique_registry());
    std::vector<std::string> types;
    for (const MaterialSchema& material : schema.materials) types.push_back(material.type);
    CHECK(types == std::vector<std::string>{"skin", "boa", "crystal", "standard"});
    REQUIRE(schema.shotOptions.size() == 1);
    CHECK(schema.shotOptions[0]->shotKey == "skinDetailScale");
    CHECK(contains(message_of([] { parse(scene_with("", R"({"type": "velvet"})")); }),
                   "objects[0].material.type: unknown material type 'velvet' (expected skin, boa, crystal, standard)"));
    CHECK(contains(message_of([] { parse(scene_with(R"(, "skinDetailScale": "fine")", R"({"type": "skin"})")); }),
                   "shots[0].skinDetailScale: must be in (0, 1] or auto, got \"fine\""));
    const Scene scene = parse(scene_with(R"(, "skinDetailScale": "auto")", R"({"type": "skin"})"));
    CHECK(scene.shots[0].options["skinDetailScale"] == "auto");
}
