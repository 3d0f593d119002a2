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
  float scrollbar_size = 12.0f;
  float grab_min_size = 16.0f;   // shortest scrollbar grab
  float resize_grip_size = 14.0f;     // side of the lower-right resize triangle
  float popup_rounding = 3.0f;
  float item_width_fraction = 0.65f;  // default widget width, a fraction of the content width
  float cell_padding_x = 4.0f;   // a table cell's content inset from its column's edges
  float cell_padding_y = 2.0f;   // ... and from its row's top and bottom

  Color text = rgba(230, 232, 235);
  Color text_disabled = rgba(128, 132, 138);
  Color window_bg = rgba(30, 32, 36);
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
  Color popup_bg = rgba(36, 38, 44, 250);
  Color scrollbar_bg = rgba(24, 26, 30, 160);
  Color scrollbar_grab = rgba(80, 86, 96);
  Color scrollbar_grab_hovered = rgba(100, 108, 120);
  Color scrollbar_grab_active = rgba(120, 130, 145);
  Color resize_grip = rgba(70, 100, 150, 120);
  Color resize_grip_hovered = rgba(90, 130, 200, 200);
  Color child_bg = rgba(0, 0, 0, 40);
  Color header = rgba(58, 90, 140, 140);           // selected selectable, collapsing header
  Color header_hovered = rgba(72, 110, 170, 190);
  Color header_active = rgba(82, 124, 190, 230);
  Color progress_fill = rgba(96, 150, 230);
  Color table_header_bg = rgba(46, 52, 64);
  Color table_row_bg_alt = rgba(255, 255, 255, 12);  // every other row, over the window
  Color table_border = rgba(70, 74, 82);
  Color checker_light = rgba(204, 204, 204);        // behind a translucent colour swatch
  Color checker_dark = rgba(128, 128, 128);

  // This style with every size multiplied by `scale` (colours unchanged).
  Style scaled(float scale) const {
    Style s = *this;
    for (float* f : {&s.window_padding, &s.window_rounding, &s.window_border, &s.frame_padding_x,
                     &s.frame_padding_y, &s.frame_rounding, &s.item_spacing_x, &s.item_spacing_y,
                     &s.inner_spacing_x, &s.indent_spacing, &s.grab_width, &s.scrollbar_size,
                     &s.grab_min_size, &s.resize_grip_size, &s.popup_rounding, &s.cell_padding_x,
                     &s.cell_padding_y})
      *f *= scale;
    return s;
  }
};

}  // namespace ui
