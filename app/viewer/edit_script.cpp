#include "app/viewer/edit_script.h"

#include <stdexcept>

#include "core/common/error.h"

namespace dtf::viewer {
namespace {

float number(const std::string& step, const std::string& text) {
  size_t used = 0;
  float v = 0;
  try {
    v = std::stof(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw InputError("--edit-steps " + step, "'" + text + "' is not a number");
  return v;
}

int index(const std::string& step, const std::string& text, int count, const char* what) {
  const float k = number(step, text);
  if (k != static_cast<float>(static_cast<int>(k)) || k < 0 || k >= static_cast<float>(count))
    throw InputError("--edit-steps " + step, std::string(what) + " " + text + " is not there (0.." + std::to_string(count - 1) + ")");
  return static_cast<int>(k);
}

void runStep(ViewerState& state, const std::string& step) {
  const size_t eq = step.find('=');
  const std::string key = step.substr(0, eq), value = eq == std::string::npos ? "" : step.substr(eq + 1);
  CodeEditor& e = state.editor;
  auto needEditor = [&] {
    if (!e.active()) throw InputError("--edit-steps " + step, "the code editor is not open (add --edit)");
  };
  auto needInterpolation = [&] {
    if (!state.interpolation.ready()) throw InputError("--edit-steps " + step, "no interpolation (add --interp)");
  };
  if (key == "reset" && eq == std::string::npos) {
    needEditor();
    e.reset();
  } else if (key == "template") {
    needEditor();
    const auto c = categoryFromName(value);
    if (!c || *c == Category::Distractor) throw InputError("--edit-steps " + step, "'" + value + "' is not a category");
    e.setTemplateCategory(*c);
  } else if (key.size() > 2 && key.compare(0, 2, "pc") == 0 && eq != std::string::npos) {
    needEditor();
    // Counted from 1 as the sliders are labelled ("PC 1").
    const int k = index(step, key.substr(2), e.pca().components() + 1, "PCA slider");
    if (k == 0) throw InputError("--edit-steps " + step, "PCA sliders count from 1");
    e.setCoefficient(k - 1, number(step, value));
  } else if (key.size() > 1 && key[0] == 'v' && eq != std::string::npos) {
    needEditor();
    e.setValue(index(step, key.substr(1), static_cast<int>(e.code().size()), "code value"), number(step, value));
  } else if (key == "t" && eq != std::string::npos) {
    needInterpolation();
    state.interpolation.setT(number(step, value));
  } else if (key == "speed" && eq != std::string::npos) {
    needInterpolation();
    state.interpolation.speed = number(step, value);
  } else {
    throw InputError("--edit-steps " + step, "expected pcK=V, vI=V, template=CATEGORY, reset, t=V or speed=V");
  }
}

}  // namespace

void runEditSteps(ViewerState& state, const std::vector<std::string>& steps, int undo) {
  state.history.observe(state, false);  // the start, if nothing was observed yet
  try {
    for (const std::string& step : steps) {
      runStep(state, step);
      state.history.observe(state, false);
    }
  } catch (const InputError& e) {
    state.error = e.what();
    return;
  }
  for (int i = 0; i < undo; ++i)
    if (!state.history.undo(state)) {
      state.error = "--undo " + std::to_string(undo) + ": only " + std::to_string(i) + " edit(s) to undo";
      return;
    }
}

}  // namespace dtf::viewer
