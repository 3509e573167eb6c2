// The live viewer: a GLFW window with sinew's renderer and a Dear ImGui panel over a Session.
#pragma once

#include <string>

namespace sinew::viewer {

struct ViewerOptions {
  std::string model;           // skeleton XML
  std::string clip;            // animation XML, or "" for none
  std::string script;          // a viewer script (see kScriptHelp), or ""
  long long frames = 0;        // close after this many frames; 0 runs until the window closes
  int width = 1280, height = 720;
};

// Opens the window and runs until it closes, the frame count is reached or the script quits.
// Returns the process exit status (0 ok, 2 bad input, 1 no display or no OpenGL); errors are
// printed to stderr.
int run_viewer(const ViewerOptions& options);

}  // namespace sinew::viewer
