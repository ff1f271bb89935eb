#pragma once
// Line plots drawn with ImGui's draw list (Debian has no ImPlot): several series on shared
// axes, a legend, and the values under the cursor.
#include <string>
#include <vector>

#include <imgui.h>

namespace evo::gui {

struct PlotSeries {
  const char* name;
  ImU32 colour;
  std::vector<float> values;  // one per generation
};

// A section title inside a panel: accent-coloured text over a rule.
void section(const char* title);

void plot_lines(const char* id, const std::vector<PlotSeries>& series, float height, const char* x_label);

}  // namespace evo::gui
