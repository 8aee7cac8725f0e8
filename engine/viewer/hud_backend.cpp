#include "engine/viewer/hud_backend.h"

#include <array>

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "engine/commands.h"
#include "engine/pipeline.h"
#include "engine/vulkan_error.h"

namespace crowd::engine::viewer {
namespace {

void check_imgui_result(VkResult result) {
  if (result < 0) check(result, "Dear ImGui's Vulkan backend");
}

}  // namespace

HudBackend::HudBackend(const Context& context, Window& window, VkRenderPass render_pass, std::uint32_t image_count)
    : context_(context) {
  // The font atlas is the only image the HUD samples.
  const std::array<VkDescriptorPoolSize, 1> sizes{{{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4}}};
  pool_ = create_descriptor_pool(context, sizes, 4, "viewer.hud_descriptors");

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini left in the user's folder; same layout every run
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  ImGui_ImplGlfw_InitForVulkan(window.get(), true);

  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = context.instance();
  info.PhysicalDevice = context.physical_device();
  info.Device = context.device();
  info.QueueFamily = context.queue_family();
  info.Queue = context.queue();
  info.DescriptorPool = pool_.get();
  info.MinImageCount = 2;
  info.ImageCount = image_count;
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = &check_imgui_result;
  ImGui_ImplVulkan_Init(&info, render_pass);

  OneTimeCommands fonts(context, "viewer.hud_fonts");
  ImGui_ImplVulkan_CreateFontsTexture(fonts.get());
  fonts.submit_and_wait();
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

HudBackend::~HudBackend() {
  context_.wait_idle();
  ImGui_ImplVulkan_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void HudBackend::new_frame(glm::vec2 position, std::uint32_t buttons, float wheel) {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(position.x, position.y);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = (buttons >> b) & 1u;
  io.MouseWheel = wheel;
  ImGui::NewFrame();
}

void HudBackend::render(VkCommandBuffer cmd) {
  ImGui::Render();
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
}

bool HudBackend::wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool HudBackend::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace crowd::engine::viewer
