#include "app.h"

#include <cstdio>

#include "engine/image_io.h"
#include "engine/vk_check.h"
#include "passes/registry.h"

namespace medusa::app {

Scene load_registered_scene(const std::string& file)
{
    return load_scene(file, scene_schema(technique_registry()));
}

OptionValues frame_options(const CommonOptions& options, const Shot& shot)
{
    OptionValues values(all_options(technique_registry()));
    for (const Option* option : values.options()) {
        const auto given = options.techniqueOptions.find(option->name);
        if (given != options.techniqueOptions.end()) values.set(*option, given->second);
    }
    values.set_from_shot(shot.options);
    return values;
}

SequenceView sequence_view(const Scene& scene, double t)
{
    const CameraPose pose = sequence_camera(scene.sequence, t);
    SequenceView view;
    view.camera.position = pose.position;
    view.camera.target = pose.target;
    view.camera.fovYDegrees = pose.fovYDegrees;
    view.shot = shot_at(scene.sequence, t);
    return view;
}

void check_sequence_time(const Scene& scene, double t, const std::string& option)
{
    if (scene.sequence.empty())
        throw InputError(scene.file.string() + ": " + option + " needs a scene with a \"sequence\"; this one has none");
    const double end = scene.sequence.duration();
    if (!(t >= 0.0 && t <= end)) {
        char why[160];
        std::snprintf(why, sizeof why, ": %s %g is outside the sequence (0 to %g s)", option.c_str(), t, end);
        throw InputError(scene.file.string() + why);
    }
}

namespace {

ContextOptions context_options(const CommonOptions& common)
{
    ContextOptions options;
    options.validation = common.validation;
    options.deviceName = common.device;
    return options;
}

}  // namespace

Headless::Headless(const CommonOptions& common, uint32_t width, uint32_t height, bool writesExr)
    : scene_(load_registered_scene(common.scene)), width_(width), height_(height)
{
    const Shot& shot = scene_.shots[find_shot(scene_, common.shot)];
    camera = Camera::from_shot(shot);
    options = frame_options(common, shot);
    if (common.time) {
        check_sequence_time(scene_, *common.time, "--time");
        if (common.shotGiven)
            time = *common.time;
        else
            set_sequence_time(*common.time);
    }

    // The scene and the options first: a bad file or value is reported before any Vulkan work
    // (loading the scene while the device was created saved 0.1 s of 2.7 s, but made a bad
    // scene file wait 0.3 s for the device with --validation).
    context_ = std::make_unique<Context>(context_options(common));
    // After the device: the Vulkan loader's own library loading would otherwise wait for it.
    if (writesExr) preload_image_codec();

    gpuScene_ = std::make_unique<GpuScene>(*context_, scene_);
    graph_ = std::make_unique<FrameGraph>(*context_);
    renderer_ =
        std::make_unique<Renderer>(*context_, *graph_, *gpuScene_, VK_FORMAT_R8G8B8A8_SRGB, technique_registry());

    ImageDesc desc;
    desc.format = VK_FORMAT_R8G8B8A8_SRGB;
    desc.width = width;
    desc.height = height;
    desc.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    output_ = std::make_unique<Image>(*context_, desc, "output");
    readback_ =
        std::make_unique<Buffer>(*context_, VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);

    commands_ = std::make_unique<FrameCommands>(*context_);
}

void Headless::set_sequence_time(double t)
{
    const SequenceView view = sequence_view(scene_, t);
    camera = view.camera;
    options.set_from_shot(scene_.sequence.shots[view.shot].options);
    time = t;
}

Headless::~Headless()
{
    if (context_) vkDeviceWaitIdle(context_->device());
}

Headless::FrameResult Headless::render(bool dumpPasses)
{
    graph_->begin_frame();
    graph_->set_dump(dumpPasses);
    FrameRequest request{camera, width_, height_, graph_->import(*output_, ImportOptions{true}), options, "", time};
    renderer_->build_frame(*graph_, request);
    graph_->add_pass("readback")
        .transfer_src(request.output)
        .record(ImageCopy{request.output, readback_->get()}, record_image_copy);

    graph_->execute(commands_->begin());
    commands_->end();
    const auto start = std::chrono::steady_clock::now();
    commands_->submit(VkSubmitInfo{VK_STRUCTURE_TYPE_SUBMIT_INFO});
    commands_->wait();
    const auto end = std::chrono::steady_clock::now();

    FrameResult result;
    result.passes = graph_->read_timings();
    result.wallMs = std::chrono::duration<double, std::milli>(end - start).count();
    return result;
}

ImageData Headless::pixels(bool linear) const
{
    ImageData image;
    image.name = "frame";
    image.width = static_cast<int>(width_);
    image.height = static_cast<int>(height_);
    image.channels = 4;
    const auto* bytes = static_cast<const uint8_t*>(readback_->mapped());
    image.pixels.resize(size_t(width_) * height_ * 4);
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        float v = bytes[i] / 255.0f;
        if (linear && i % 4 != 3) v = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
        image.pixels[i] = v;
    }
    return image;
}

int finish(int code, bool validation)
{
    if (!validation) return code;
    const uint32_t messages = Context::validation_messages();
    if (messages > 0) {
        std::fprintf(stderr, "medusa: validation reported %u message(s)\n", messages);
        return code == kOk ? kValidation : code;
    }
    return code;
}

}  // namespace medusa::app
