// What the viewer reacts to: the window's events, or the same events replayed from a script
// (`crowd view --script`), so that tests drive the real UI path.
#pragma once
#include <glm/vec2.hpp>

namespace crowd::engine::viewer {

enum class InputKind { Move, PlaneMove, Press, Release, Scroll, Key, Resize };

// Mouse buttons as GLFW numbers them.
inline constexpr int kMouseLeft = 0;
inline constexpr int kMouseRight = 1;
inline constexpr int kMouseMiddle = 2;

struct InputEvent {
  InputKind kind = InputKind::Move;
  glm::vec2 position{0.0f};  // Move: window pixels, origin top left; PlaneMove: metres on
                             // Model-1's motion plane (its chain-root frame's x, y)
  int button = kMouseLeft;   // Press, Release
  float scroll = 0.0f;       // Scroll: wheel steps, positive away from the user (zoom in)
  int key = 0;               // Key: a GLFW key code (a press; the viewer acts on presses)
  bool shift = false;        // Key, Press: Shift held
  int width = 0, height = 0; // Resize: the window's new size
};

}  // namespace crowd::engine::viewer
