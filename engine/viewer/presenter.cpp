#include "engine/viewer/presenter.h"

#include <string>

#include "engine/barriers.h"
#include "engine/vulkan_error.h"

namespace crowd::engine::viewer {
namespace {

UniqueHandle<VkSemaphore> make_semaphore(const Context& context, const std::string& name) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore semaphore = VK_NULL_HANDLE;
  CROWD_VK(vkCreateSemaphore(context.device(), &info, nullptr, &semaphore));
  context.name(semaphore, name);
  return {context.device(), semaphore, vkDestroySemaphore};
}

std::string numbered(const char* name, std::uint32_t i) {
  std::string text(name);
  text += '.';
  text += std::to_string(i);
  return text;
}

}  // namespace

Presenter::Presenter(const Context& context, Window& window, VkPresentModeKHR mode)
    : context_(context), window_(window) {
  swapchain_ = std::make_unique<Swapchain>(context, window.create_surface(context.instance()), mode);
  window_extent_ = window.framebuffer_extent();
  if (!swapchain_->recreate(window_extent_))
    throw NoDeviceError("the window has no size yet (0 x 0): cannot build its swapchain");

  VkAttachmentDescription color{};
  color.format = swapchain_->format();
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;  // the blitted crowd
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  color.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &reference;
  // In: after the blit wrote the image. Out: before a screenshot copy reads it (presentation
  // itself waits on the semaphore).
  const std::array<VkSubpassDependency, 2> dependencies{{
      {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
       VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, 0},
      {0, VK_SUBPASS_EXTERNAL, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
       VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT, 0},
  }};
  VkRenderPassCreateInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  pass.attachmentCount = 1;
  pass.pAttachments = &color;
  pass.subpassCount = 1;
  pass.pSubpasses = &subpass;
  pass.dependencyCount = static_cast<std::uint32_t>(dependencies.size());
  pass.pDependencies = dependencies.data();
  VkRenderPass render_pass = VK_NULL_HANDLE;
  CROWD_VK(vkCreateRenderPass(context.device(), &pass, nullptr, &render_pass));
  render_pass_ = {context.device(), render_pass, vkDestroyRenderPass};
  context.name(render_pass, "viewer.overlay_pass");
  create_framebuffers();

  for (std::uint32_t s = 0; s < kFramesInFlight; ++s) {
    Slot& slot = slots_[s];
    slot.recorder = std::make_unique<CommandRecorder>(context, numbered("viewer.frame", s));
    slot.fence = std::make_unique<Fence>(context, true, numbered("viewer.frame.fence", s));
    slot.acquired = make_semaphore(context, numbered("viewer.acquired", s));
  }
}

Presenter::~Presenter() { context_.wait_idle(); }

void Presenter::create_framebuffers() {
  framebuffers_.clear();
  rendered_.clear();
  const VkExtent2D extent = swapchain_->extent();
  for (std::uint32_t i = 0; i < swapchain_->image_count(); ++i) {
    const VkImageView view = swapchain_->view(i);
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = render_pass_.get();
    info.attachmentCount = 1;
    info.pAttachments = &view;
    info.width = extent.width;
    info.height = extent.height;
    info.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    CROWD_VK(vkCreateFramebuffer(context_.device(), &info, nullptr, &framebuffer));
    framebuffers_.emplace_back(context_.device(), framebuffer, vkDestroyFramebuffer);
    rendered_.push_back(make_semaphore(context_, numbered("viewer.rendered", i)));
  }
}

void Presenter::rebuild() {
  const VkExtent2D extent = window_.framebuffer_extent();
  if (extent.width == 0 || extent.height == 0) {  // minimised: keep the old one until restored
    stale_ = true;
    return;
  }
  context_.wait_idle();
  framebuffers_.clear();
  const bool built = swapchain_->recreate(extent);
  create_framebuffers();  // for the new images, or again for the old ones
  if (!built) return;     // minimised meanwhile: stay stale, try again next frame
  window_extent_ = extent;
  stale_ = false;
  ++rebuilds_;
}

std::optional<Presenter::Frame> Presenter::begin_frame() {
  const VkExtent2D window = window_.framebuffer_extent();
  if (window.width == 0 || window.height == 0) return std::nullopt;  // minimised
  // Against the window size the swapchain was built for, not its own extent: a surface may
  // clamp the extent, and comparing with that would rebuild every frame.
  if (stale_ || window.width != window_extent_.width || window.height != window_extent_.height) {
    stale_ = true;
    rebuild();
    if (stale_) return std::nullopt;
  }
  Frame frame;
  frame.slot = next_slot_;
  Slot& slot = slots_[frame.slot];
  slot.fence->wait();
  if (!swapchain_->acquire(slot.acquired.get(), frame.image)) {
    rebuild();
    return std::nullopt;  // the fence stays signalled: nothing was submitted
  }
  slot.fence->reset();
  next_slot_ = (next_slot_ + 1) % kFramesInFlight;
  frame.cmd = slot.recorder->begin();
  return frame;
}

void Presenter::blit(const Frame& frame, VkImage source) {
  const VkImage image = swapchain_->image(frame.image);
  // After the acquire semaphore (waited for at the blit stage); the old contents are discarded.
  image_barrier(frame.cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, {VK_PIPELINE_STAGE_2_BLIT_BIT, 0},
                {VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
  // A blit, not a copy: it reorders the channels (RGBA target, BGRA swapchain) at the same size.
  const VkExtent2D extent = swapchain_->extent();
  const VkOffset3D corner{static_cast<std::int32_t>(extent.width), static_cast<std::int32_t>(extent.height), 1};
  VkImageBlit region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.srcOffsets[1] = corner;
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstOffsets[1] = corner;
  vkCmdBlitImage(frame.cmd, source, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 1, &region, VK_FILTER_NEAREST);
}

void Presenter::begin_overlay_pass(const Frame& frame) {
  VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  info.renderPass = render_pass_.get();
  info.framebuffer = framebuffers_[frame.image].get();
  info.renderArea = {{0, 0}, swapchain_->extent()};
  vkCmdBeginRenderPass(frame.cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
}

void Presenter::end_overlay_pass(const Frame& frame) { vkCmdEndRenderPass(frame.cmd); }

void Presenter::end_frame(const Frame& frame, bool capture) {
  Slot& slot = slots_[frame.slot];
  const VkImage image = swapchain_->image(frame.image);
  if (capture) {
    const VkExtent2D extent = swapchain_->extent();
    const VkDeviceSize bytes = VkDeviceSize{extent.width} * extent.height * 4;
    if (capture_.size() < bytes)
      capture_ = Buffer(context_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback, "viewer.screenshot");
    image_barrier(frame.cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                  {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(frame.cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, capture_.get(), 1, &region);
    image_barrier(frame.cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, {VK_PIPELINE_STAGE_2_COPY_BIT, 0},
                  {VK_PIPELINE_STAGE_2_NONE, 0});
    copies_to_host_barrier(frame.cmd);
    capture_slot_ = frame.slot;
    capture_extent_ = extent;
  }
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = slot.acquired.get();
  wait.stageMask = VK_PIPELINE_STAGE_2_BLIT_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = rendered_[frame.image].get();
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  slot.recorder->submit(slot.fence->get(), &wait, &signal);
  if (!swapchain_->present(rendered_[frame.image].get(), frame.image)) stale_ = true;
}

RgbaImage Presenter::captured() {
  RgbaImage image;
  if (!capture_slot_) return image;
  slots_[*capture_slot_].fence->wait();
  image.width = capture_extent_.width;
  image.height = capture_extent_.height;
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(capture_.mapped());
  image.pixels.assign(bytes, bytes + std::size_t{image.width} * image.height * 4);
  if (swapchain_->bgra())
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) std::swap(image.pixels[i], image.pixels[i + 2]);
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return image;
}

}  // namespace crowd::engine::viewer
