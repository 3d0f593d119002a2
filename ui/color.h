// Colour widgets: a swatch showing a colour, and an editor of four components.
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

// A rectangle filled with `color` (size.x, size.y <= 0: a frame's height), over a checkerboard
// when the colour is translucent, with the label's shown text on its right. Hovering it shows
// a tooltip with the components (0-255) and the hex code, so do not add another tooltip to
// it. True on the frame it is clicked.
bool color_swatch(Context& ctx, std::string_view label, Color color, Vec2 size = {});

// Four drag fields R, G, B, A (0-255 on screen, one step per pixel; `rgba` holds 0-1), a
// swatch of the result and the label, in the default item width. True on the frames a
// component changed; a changed component is stored as step / 255.
bool color_edit(Context& ctx, std::string_view label, float rgba[4]);

}  // namespace ui
