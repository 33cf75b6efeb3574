// The viewer's test scripts (versor-view --window --script FILE): each line is
// `SECONDS ACTION [ARGUMENT]`, run once the window has been open that long; `#` starts a comment.
// Actions: `key NAME` (a key press: F1, F12, T, D, M, S, R, N, SPACE, LEFT, RIGHT, Q, ESCAPE),
// `panel on|off`, `open PATH` (as a file dropped on the window), `screenshot PATH` (a PNG of the
// window as it shows, panel included when on, once a file being opened has loaded), `quit`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

struct ScriptStep {
  double seconds = 0.0;
  std::string action;    // key, panel, open, screenshot, quit
  std::string argument;  // the key's name, on or off, the file to open, the PNG's path
  int key = 0;           // for `key`: the GLFW key code
  int line = 0;
};

// Reads and checks the whole script, steps in the order of their times. Throws versor::Error
// naming the file and line of the first problem (an unknown action or key, a missing or extra
// argument, a time that is not a number or goes back).
std::vector<ScriptStep> read_script(const std::filesystem::path& file);
