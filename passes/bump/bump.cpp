#include "bump.h"

namespace medusa {

const Option& bump_form_option()
{
    static const Option option{
        .name = "bump-form",
        .help = "bump mapping: screen-space (the talk's three taps), surface-gradient (Mikkelsen) or normal-map",
        .kind = OptionKind::Choice,
        .choices = {"screen-space", "surface-gradient", "normal-map"},
        .defaultValue = "screen-space",
        // Every pass that evaluates bumped_normal().
        .sweep = {{"screen-space", "surface-gradient", "normal-map"}, {"skin.texture-space", "skin.composite", "boa"}},
    };
    return option;
}

BumpForm bump_form(const OptionValues& options)
{
    return BumpForm(options.choice(bump_form_option()));
}

std::vector<std::string> bump_defines(BumpForm form, uint32_t mapCount)
{
    return {"BUMP_FORM=" + std::to_string(uint32_t(form)) + "u", "BUMP_MAPS=" + std::to_string(mapCount) + "u"};
}

const std::string& bump_form_name(BumpForm form)
{
    return bump_form_option().choices.at(size_t(form));
}

const TechniqueInfo& bump_technique()
{
    static const TechniqueInfo info{
        .name = "bump",
        .options = {&bump_form_option()},
    };
    return info;
}

}  // namespace medusa
