// Sizes (logical pixels, multiplied by the content scale each frame) and colours of the UI.
#pragma once

#include "ui/types.h"

namespace ui {

struct Style {
  float window_padding = 8.0f;
  float window_rounding = 4.0f;
  float window_border = 1.0f;
  float frame_padding_x = 6.0f;
  float frame_padding_y = 3.0f;
  float frame_rounding = 3.0f;
  float item_spacing_x = 8.0f;
  float item_spacing_y = 4.0f;
  float inner_spacing_x = 6.0f;  // between a widget's frame and its label
  float indent_spacing = 20.0f;
  float grab_width = 10.0f;      // slider grab
  float item_width_fraction = 0.65f;  // default widget width, a fraction of the content width

  Color text = rgba(230, 232, 235);
  Color text_disabled = rgba(128, 132, 138);
  Color window_bg = rgba(30, 32, 36, 245);
  Color title_bg = rgba(42, 46, 54);
  Color title_bg_active = rgba(52, 78, 120);
  Color border = rgba(70, 74, 82);
  Color frame_bg = rgba(48, 52, 60);
  Color frame_bg_hovered = rgba(62, 68, 80);
  Color frame_bg_active = rgba(72, 80, 96);
  Color button = rgba(58, 90, 140);
  Color button_hovered = rgba(72, 110, 170);
  Color button_active = rgba(46, 74, 118);
  Color check_mark = rgba(120, 180, 255);
  Color slider_grab = rgba(96, 150, 230);
  Color slider_grab_active = rgba(130, 180, 255);
  Color separator = rgba(70, 74, 82);
  Color text_selection = rgba(66, 110, 180, 160);

  // This style with every size multiplied by `scale` (colours unchanged).
  Style scaled(float scale) const {
    Style s = *this;
    for (float* f : {&s.window_padding, &s.window_rounding, &s.window_border, &s.frame_padding_x,
                     &s.frame_padding_y, &s.frame_rounding, &s.item_spacing_x, &s.item_spacing_y,
                     &s.inner_spacing_x, &s.indent_spacing, &s.grab_width})
      *f *= scale;
    return s;
  }
};

}  // namespace ui
