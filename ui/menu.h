// The main menu bar along the top of the display, its menus (popups that open on a press and
// follow the mouse from one menu title to the next while one is open), and menu items.
//
//   if (ui::begin_main_menu_bar(ctx)) {
//     if (ui::begin_menu(ctx, "View")) { if (ui::menu_item(ctx, "Reset")) ...; ui::end_menu(ctx); }
//     ui::end_main_menu_bar(ctx);
//   }
//   const float top = ui::main_menu_bar_height(ctx);   // the rest of the display starts here
#pragma once

#include <string_view>

#include "ui/context.h"

namespace ui {

float main_menu_bar_height(const Context& ctx);
bool begin_main_menu_bar(Context& ctx);
void end_main_menu_bar(Context& ctx);
// A title in the bar; true while its menu is open (pair with end_menu only then).
bool begin_menu(Context& ctx, std::string_view label);
void end_menu(Context& ctx);
// Text on the bar after the menus (a status), on the titles' baseline.
void menu_bar_text(Context& ctx, std::string_view text, bool disabled = true);
// A row of the open menu: the label, a check mark when `selected` is given and true, the
// shortcut text right-aligned. A click toggles *selected, closes the menu and returns true.
bool menu_item(Context& ctx, std::string_view label, std::string_view shortcut = {}, bool* selected = nullptr);

}  // namespace ui
