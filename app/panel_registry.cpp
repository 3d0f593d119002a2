// silclip — the registry of the application's panels (panel.h): the one list the workbench
// builds its panels from, in the order they are called each frame. The Viewport comes first:
// its picture is rendered before the panels that reuse it (the Stencil panel) and its overlays
// are collected from all the others. Adding a panel: its file app/panel_<name>.cpp defines
// make_<name>_panel(), and one line below names it.
#include "panel.h"

#define SILCLIP_PANEL_LIST(X) \
  X(viewport)                 \
  X(hull)                     \
  X(nesting)                  \
  X(slice)                    \
  X(stencil)                  \
  X(atlas)                    \
  X(forest)                   \
  X(contours)                 \
  X(stats)

namespace silclip {

#define SILCLIP_DECLARE_PANEL(name) std::unique_ptr<Panel> make_##name##_panel();
SILCLIP_PANEL_LIST(SILCLIP_DECLARE_PANEL)
#undef SILCLIP_DECLARE_PANEL

std::vector<std::unique_ptr<Panel>> make_panels() {
  std::vector<std::unique_ptr<Panel>> panels;
#define SILCLIP_MAKE_PANEL(name) panels.push_back(make_##name##_panel());
  SILCLIP_PANEL_LIST(SILCLIP_MAKE_PANEL)
#undef SILCLIP_MAKE_PANEL
  return panels;
}

}  // namespace silclip
