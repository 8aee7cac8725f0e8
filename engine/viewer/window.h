// The viewer's GLFW window: creation, its Vulkan surface, and its events as InputEvents. The
// only place besides the HUD backend that touches GLFW (engine/viewer/README.md).
#pragma once
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <vulkan/vulkan.h>

#include "engine/viewer/input_events.h"

struct GLFWwindow;

namespace crowd::engine::viewer {

class Window {
 public:
  // Throws NoDeviceError when there is no display (or GLFW cannot start) or no Vulkan loader.
  Window(const std::string& title, int width, int height);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // Instance extensions the window system needs for a surface (call after constructing).
  static std::vector<std::string> required_instance_extensions();

  GLFWwindow* get() const { return window_; }
  VkSurfaceKHR create_surface(VkInstance instance) const;
  // The window's size in screen coordinates (the units of cursor positions).
  glm::vec2 size() const;
  // Framebuffer pixels; 0 × 0 while minimised.
  VkExtent2D framebuffer_extent() const;
  bool should_close() const;
  void request_close();
  void set_size(int width, int height);
  // Processes window events until the framebuffer is width × height, for at most a second (the
  // window system applies a resize asynchronously). Events seen meanwhile are kept for poll().
  void wait_for_framebuffer(int width, int height);
  // Processes pending window events; those that reached the window since the last call are
  // appended to `events` unless `record` is false (a script drives the viewer instead).
  void poll(std::vector<InputEvent>& events, bool record);
  // Blocks until an event arrives (while minimised, instead of spinning).
  void wait();

 private:
  GLFWwindow* window_ = nullptr;
  std::vector<InputEvent> pending_;
  friend struct WindowCallbacks;
};

}  // namespace crowd::engine::viewer
