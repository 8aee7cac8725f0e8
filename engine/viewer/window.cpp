#include "engine/viewer/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "engine/vulkan_error.h"

namespace crowd::engine::viewer {

struct WindowCallbacks {
  static Window& of(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }
  static void cursor(GLFWwindow* w, double x, double y) {
    InputEvent e;
    e.kind = InputKind::Move;
    e.position = {static_cast<float>(x), static_cast<float>(y)};
    of(w).pending_.push_back(e);
  }
  static void button(GLFWwindow* w, int button, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_RELEASE) return;
    InputEvent e;
    e.kind = action == GLFW_PRESS ? InputKind::Press : InputKind::Release;
    e.button = button;
    e.shift = (mods & GLFW_MOD_SHIFT) != 0;
    of(w).pending_.push_back(e);
  }
  static void scroll(GLFWwindow* w, double, double dy) {
    InputEvent e;
    e.kind = InputKind::Scroll;
    e.scroll = static_cast<float>(dy);
    of(w).pending_.push_back(e);
  }
  static void key(GLFWwindow* w, int key, int, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    InputEvent e;
    e.kind = InputKind::Key;
    e.key = key;
    e.shift = (mods & GLFW_MOD_SHIFT) != 0;
    of(w).pending_.push_back(e);
  }
};

Window::Window(const std::string& title, int width, int height) {
  if (!glfwInit())
    throw NoDeviceError("cannot open a window: GLFW found no display (set DISPLAY, or run under xvfb-run -a)");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw NoDeviceError("cannot open a window: GLFW found no Vulkan loader");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw NoDeviceError("cannot open a " + std::to_string(width) + " x " + std::to_string(height) + " window");
  }
  glfwSetWindowUserPointer(window_, this);
  // Installed before the HUD's: ImGui's GLFW backend chains to these.
  glfwSetCursorPosCallback(window_, &WindowCallbacks::cursor);
  glfwSetMouseButtonCallback(window_, &WindowCallbacks::button);
  glfwSetScrollCallback(window_, &WindowCallbacks::scroll);
  glfwSetKeyCallback(window_, &WindowCallbacks::key);
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<std::string> Window::required_instance_extensions() {
  std::uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw NoDeviceError("GLFW cannot present Vulkan images on this display");
  return {names, names + count};
}

VkSurfaceKHR Window::create_surface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  CROWD_VK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
  return surface;
}

glm::vec2 Window::size() const {
  int width = 0, height = 0;
  glfwGetWindowSize(window_, &width, &height);
  return {static_cast<float>(width), static_cast<float>(height)};
}

VkExtent2D Window::framebuffer_extent() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)};
}

bool Window::should_close() const { return glfwWindowShouldClose(window_) != 0; }
void Window::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::set_size(int width, int height) { glfwSetWindowSize(window_, width, height); }

void Window::poll(std::vector<InputEvent>& events, bool record) {
  glfwPollEvents();
  if (record) events.insert(events.end(), pending_.begin(), pending_.end());
  pending_.clear();
}

void Window::wait() { glfwWaitEventsTimeout(0.1); }

void Window::wait_for_framebuffer(int width, int height) {
  for (int i = 0; i < 100; ++i) {
    const VkExtent2D e = framebuffer_extent();
    if (static_cast<int>(e.width) == width && static_cast<int>(e.height) == height) return;
    glfwWaitEventsTimeout(0.01);
  }
}

}  // namespace crowd::engine::viewer
