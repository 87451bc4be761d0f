#include "technique.h"

#include <stdexcept>

#include "kept_image.h"
#include "morph_deformer.h"
#include "msaa.h"

namespace medusa {

SceneSchema scene_schema(const TechniqueList& techniques)
{
    SceneSchema schema;
    schema.materials.clear();
    for (const TechniqueInfo* info : techniques)
        if (!info->material.empty()) schema.materials.push_back({info->material, info->readParams});
    for (const Option* option : all_options(techniques))
        if (!option->shotKey.empty()) schema.shotOptions.push_back(option);
    return schema;
}

const TechniqueInfo& frame_info()
{
    static const TechniqueInfo info{
        .name = "frame",
        .options = {&msaa_option(), &keep_option()},
        .benchGroups = {{kMsaaResolveGroup, "MSAA resolve"}, {kMorphGroup, "morph targets"}},
    };
    return info;
}

std::vector<const Option*> all_options(const TechniqueList& techniques)
{
    std::vector<const Option*> options = frame_info().options;
    for (const TechniqueInfo* info : techniques)
        for (const Option* option : info->options) {
            for (const Option* other : options)
                if (other->name == option->name)
                    throw std::logic_error("option --" + option->name + " is declared twice");
            options.push_back(option);
        }
    return options;
}

const TechniqueInfo* technique_of_group(const TechniqueList& techniques, const std::string& id)
{
    for (const BenchGroup& group : frame_info().benchGroups)
        if (group.id == id) return &frame_info();
    for (const TechniqueInfo* info : techniques)
        for (const BenchGroup& group : info->benchGroups)
            if (group.id == id) return info;
    return nullptr;
}

}  // namespace medusa
