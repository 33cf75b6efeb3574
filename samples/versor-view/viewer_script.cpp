#include "viewer_script.h"

#include <GLFW/glfw3.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "versor/error.h"

namespace {

const std::map<std::string, int>& key_names() {
  static const std::map<std::string, int> keys = {
      {"F1", GLFW_KEY_F1},        {"F12", GLFW_KEY_F12},     {"T", GLFW_KEY_T},
      {"D", GLFW_KEY_D},          {"M", GLFW_KEY_M},         {"S", GLFW_KEY_S},
      {"R", GLFW_KEY_R},          {"N", GLFW_KEY_N},         {"SPACE", GLFW_KEY_SPACE},
      {"LEFT", GLFW_KEY_LEFT},    {"RIGHT", GLFW_KEY_RIGHT}, {"Q", GLFW_KEY_Q},
      {"ESCAPE", GLFW_KEY_ESCAPE}};
  return keys;
}

}  // namespace

std::vector<ScriptStep> read_script(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw versor::Error(file.string() + ": cannot read the script");
  std::vector<ScriptStep> steps;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    const std::string where = file.string() + ":" + std::to_string(line) + ": ";
    if (const size_t hash = text.find('#'); hash != std::string::npos) text.resize(hash);
    std::istringstream words(text);
    std::string time;
    if (!(words >> time)) continue;  // blank
    ScriptStep step;
    step.line = line;
    char* end = nullptr;
    step.seconds = std::strtod(time.c_str(), &end);
    if (*end != '\0' || !std::isfinite(step.seconds) || step.seconds < 0.0)
      throw versor::Error(where + "'" + time + "' is not a time in seconds");
    if (!steps.empty() && step.seconds < steps.back().seconds)
      throw versor::Error(where + "the time goes back (" + time + " s after " +
                          std::to_string(steps.back().seconds) + " s)");
    if (!(words >> step.action)) throw versor::Error(where + "an action is missing");
    words >> step.argument;
    std::string extra;
    if (words >> extra) throw versor::Error(where + "unexpected '" + extra + "'");
    const bool wants_argument = step.action != "quit";
    if (step.action == "key") {
      const auto found = key_names().find(step.argument);
      if (found == key_names().end())
        throw versor::Error(where + "unknown key '" + step.argument + "'");
      step.key = found->second;
    } else if (step.action == "panel") {
      if (step.argument != "on" && step.argument != "off")
        throw versor::Error(where + "panel wants on or off, got '" + step.argument + "'");
    } else if (step.action != "screenshot" && step.action != "quit" && step.action != "open") {
      throw versor::Error(where + "unknown action '" + step.action +
                          "' (key, panel, open, screenshot, quit)");
    }
    if (wants_argument && step.argument.empty())
      throw versor::Error(where + step.action + " needs an argument");
    if (!wants_argument && !step.argument.empty())
      throw versor::Error(where + "quit takes no argument");
    steps.push_back(step);
  }
  return steps;
}
