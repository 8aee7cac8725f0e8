// `crowd view --script FILE`: input events replayed at given frames. One event per line:
//
//   # comment                   (blank lines and comments are skipped)
//   FRAME move X Y              cursor to window pixel (X, Y), origin top left
//   FRAME plane X Y             record mode: cursor to where the point (X, Y) m of Model-1's
//                               motion plane (its chain-root frame) appears, whatever the
//                               window's size; ignored outside record mode
//   FRAME press left|right|middle [shift]
//   FRAME release left|right|middle
//   FRAME scroll STEPS          wheel steps, positive zooms in
//   FRAME key NAME [shift]      a key press: a letter, a digit, space, escape, enter, tab, left,
//                               right, up, down, period, comma, minus, equal, [ or ]
//   FRAME resize W H            the window is resized to W × H (screen coordinates: pixels,
//                               unless the display scales windows)
//
// FRAME counts from 0 and never decreases from one line to the next; several events may share a
// frame and run in file order before that frame is drawn. Errors are InputError "FILE:LINE: ...".
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/viewer/input_events.h"

namespace crowd::engine::viewer {

struct ScriptedEvent {
  int frame = 0;
  InputEvent event;
};

std::vector<ScriptedEvent> parse_input_script(std::string_view text, const std::string& source);
std::vector<ScriptedEvent> load_input_script(const std::filesystem::path& path);

// The GLFW key code of a script key name, or -1.
int key_from_name(std::string_view name);

}  // namespace crowd::engine::viewer
