#include "demo_overlay.h"

#include <algorithm>
#include <cfloat>

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "engine/pipeline.h"
#include "engine/vk_check.h"

namespace medusa::app {

namespace {

void check_imgui(VkResult result)
{
    if (result != VK_SUCCESS) throw_vk_error(result, "Dear ImGui Vulkan backend", __FILE__, __LINE__);
}

// A NUL-separated list for ImGui::Combo.
std::string combo_items(const std::vector<std::string>& items)
{
    std::string out;
    for (const std::string& item : items) out += item + '\0';
    return out;
}

void choice_widget(const Option& option, OptionValues& values)
{
    int index = values.choice(option);
    if (ImGui::Combo(option.name.c_str(), &index, combo_items(option.choices).c_str()))
        values.set(option, option.choices[size_t(index)]);
}

void toggle_widget(const Option& option, OptionValues& values)
{
    bool on = values.toggle(option);
    if (ImGui::Checkbox(option.name.c_str(), &on)) values.set(option, on ? "on" : "off");
}

// A checkbox for "auto" (where allowed) and a slider over (min, max].
void scale_widget(const Option& option, OptionValues& values)
{
    const std::optional<float> scale = values.scale(option);
    bool automatic = !scale;
    if (option.allowAuto && ImGui::Checkbox(("auto " + option.name).c_str(), &automatic))
        values.set(option, automatic ? "auto" : std::to_string(option.max));
    if (automatic) return;
    float value = scale.value_or(option.max);
    const float lowest = option.min + (option.max - option.min) / 8.0f;
    if (ImGui::SliderFloat(option.name.c_str(), &value, lowest, option.max)) values.set(option, std::to_string(value));
}

// The panel's place and largest width; widgets are this wide, their labels beside them.
constexpr float kMargin = 10.0f;
constexpr float kWidth = 440.0f;
constexpr float kItemWidth = 180.0f;
constexpr const char* kHelp = "drag: orbit, right-drag: pan, wheel: zoom, 1-9: shots, N/P: next/previous shot, "
                              "R: reload shaders, Esc/Q: quit";

constexpr const char* kSequenceHelp =
    "Space: play/pause, Left/Right: one frame (1/24 s) back/forward, Home: start, C: back to the sequence's "
    "camera (a shot key or a drag frees it)";

// What the techniques report under `name` in the last frame, or "-".
std::string report_value(const std::vector<TechniqueReport>& reports, const std::string& name)
{
    for (const TechniqueReport& report : reports)
        for (const ReportLine& line : report.lines)
            if (line.name == name) return line.value;
    return "-";
}

// The scrubber (dragging it seeks, which pauses), play/pause, the time, the playing shot, its
// skinDetailScale and the one the skin used, and whose camera it is.
void sequence_widgets(OverlayState& state)
{
    Playback& playback = *state.playback;
    if (ImGui::Button(playback.playing ? "pause (Space)" : "play (Space)")) playback.playing = !playback.playing;
    ImGui::SameLine();
    ImGui::Text("%.1f / %.1f s", playback.time, playback.duration);
    float time = float(playback.time);
    if (ImGui::SliderFloat("time", &time, 0.0f, float(playback.duration), "%.2f s")) playback.seek(time);
    ImGui::Text("shot %s", state.sequence.shot.c_str());
    ImGui::Text("skinDetailScale: shot %s, used %s", state.sequence.detailScale.c_str(),
                report_value(state.reports, "skinDetailScale").c_str());
    ImGui::Text("camera: %s", playback.sequenceCamera ? "the sequence's" : "free");
    if (!playback.sequenceCamera) {
        ImGui::SameLine();
        if (ImGui::Button("sequence camera (C)")) state.sequenceCameraRequested = true;
    }
    ImGui::TextWrapped("%s", kSequenceHelp);
}

void option_widgets(OptionValues& values)
{
    for (const Option* option : values.options()) {
        switch (option->kind) {
        case OptionKind::Choice: choice_widget(*option, values); break;
        case OptionKind::Toggle: toggle_widget(*option, values); break;
        case OptionKind::Scale: scale_widget(*option, values); break;
        }
    }
}

// The reload button, and the last reload's compile error (red, until a reload succeeds).
void reload_widgets(OverlayState& state)
{
    if (ImGui::Button("reload shaders (R)")) state.reloadRequested = true;
    if (state.reloadError.empty()) return;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
    ImGui::TextWrapped("shader reload failed, the previous shaders stay:\n%s", state.reloadError.c_str());
    ImGui::PopStyleColor();
}

// The frame's medians, a plot of the last frames' GPU time and each bench group as a tree
// (collapsed) of its passes.
void timing_widgets(const FrameStats& stats, uint32_t framesInFlight)
{
    ImGui::Text("frame: GPU %.2f ms, CPU record %.2f ms", stats.gpu_ms(), stats.cpu_ms());
    ImGui::Text("(medians of %zu frames; %u frames in flight)", FrameStats::kMedianFrames, framesInFlight);
    const std::vector<float>& history = stats.gpu_history();
    const std::string caption = "GPU ms, last " + std::to_string(history.size()) + " frames";
    ImGui::PlotLines("##gpu", history.data(), int(history.size()), 0, caption.c_str(), 0.0f, FLT_MAX,
                     ImVec2(kWidth - 2 * kMargin - 16.0f, 50.0f));
    for (const FrameStats::Group& group : stats.groups()) {
        if (!ImGui::TreeNode(group.label.c_str(), "%-30s %8.2f ms", group.label.c_str(), group.ms)) continue;
        for (const FrameStats::Pass& pass : group.passes) ImGui::Text("%-28s %8.2f ms", pass.name.c_str(), pass.ms);
        ImGui::TreePop();
    }
}

}  // namespace

Overlay::Overlay(Context& context, const Window& window, VkRenderPass renderPass, uint32_t imageCount)
{
    constexpr uint32_t kFontAndImageSets = 16;  // the font atlas, and room for the backend's own use
    pool_ = create_descriptor_pool(context, kFontAndImageSets,
                                   {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFontAndImageSets}},
                                   VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT);
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui_ImplGlfw_InitForVulkan(window.get(), true);
    ImGui_ImplVulkan_InitInfo initInfo{};
    initInfo.Instance = context.instance();
    initInfo.PhysicalDevice = context.physical();
    initInfo.Device = context.device();
    initInfo.QueueFamily = context.queue_family();
    initInfo.Queue = context.queue();
    initInfo.DescriptorPool = pool_;
    initInfo.MinImageCount = 2;
    initInfo.ImageCount = imageCount;
    initInfo.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    initInfo.CheckVkResultFn = check_imgui;
    ImGui_ImplVulkan_Init(&initInfo, renderPass);
    context.submit_and_wait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Overlay::~Overlay()
{
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool Overlay::wants_mouse() const
{
    return ImGui::GetIO().WantCaptureMouse;
}
bool Overlay::wants_keyboard() const
{
    return ImGui::GetIO().WantCaptureKeyboard;
}
float Overlay::mouse_wheel() const
{
    return ImGui::GetIO().MouseWheel;
}

void Overlay::begin_frame()
{
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void Overlay::build(OverlayState& state, const std::string& deviceName)
{
    const ImVec2 screen = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(kMargin, kMargin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(kWidth, std::max(screen.y - 2 * kMargin, 100.0f)));
    ImGui::Begin("medusa", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::PushItemWidth(kItemWidth);
    ImGui::Text("%s", deviceName.c_str());
    ImGui::Text("%s", state.shotLabel.c_str());
    ImGui::TextWrapped("%s", kHelp);
    reload_widgets(state);
    for (const TechniqueReport& report : state.reports)
        for (const ReportLine& line : report.lines) ImGui::Text("%s: %s", line.name.c_str(), line.value.c_str());
    if (state.playback && ImGui::CollapsingHeader("Sequence", ImGuiTreeNodeFlags_DefaultOpen)) sequence_widgets(state);
    if (ImGui::CollapsingHeader("options", ImGuiTreeNodeFlags_DefaultOpen)) option_widgets(*state.options);
    std::vector<std::string> images = {"final frame"};
    images.insert(images.end(), state.imageNames.begin(), state.imageNames.end());
    ImGui::Combo("show", &state.shownImage, combo_items(images).c_str());
    if (ImGui::CollapsingHeader("timings", ImGuiTreeNodeFlags_DefaultOpen))
        timing_widgets(state.stats, state.framesInFlight);
    ImGui::PopItemWidth();
    ImGui::End();
    ImGui::Render();
}

void Overlay::record(VkCommandBuffer cmd)
{
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
}

}  // namespace medusa::app
