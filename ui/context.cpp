#include "ui/context.h"

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <iterator>
#include <utility>

namespace ui {

Context::Context(FontConfig font_config) : font_config_(std::move(font_config)) {
  id_stack_.push_back(kIdRootSeed);
  metrics_ = style;
}

void Context::begin_frame() {
  ++frame_;
  for (int b = 0; b < kMouseButtonCount; ++b) {
    mouse_pressed_[b] = input.mouse_down[b] && !prev_mouse_down_[b];
    mouse_released_[b] = !input.mouse_down[b] && prev_mouse_down_[b];
    prev_mouse_down_[b] = input.mouse_down[b];
  }
  for (int k = 0; k < static_cast<int>(Key::Count); ++k) {
    key_presses_[k] = input.key_down[k] ? (prev_key_down_[k] ? 0 : 1) + input.key_repeats[k] : 0;
    prev_key_down_[k] = input.key_down[k];
  }
  mouse_delta_ = has_prev_mouse_ ? input.mouse_pos - prev_mouse_pos_ : Vec2{};
  prev_mouse_pos_ = input.mouse_pos;
  has_prev_mouse_ = true;
  delta_time_ = frame_ == 1 ? 0.0f : static_cast<float>(std::max(0.0, input.time - prev_time_));
  prev_time_ = input.time;

  const float scale = input.content_scale > 0.0f ? input.content_scale : 1.0f;
  if (scale != font_scale_) {
    font_.build(font_config_, scale);
    font_scale_ = scale;
  }
  metrics_ = style.scaled(scale);

  id_stack_.assign(1, kIdRootSeed);
  cursor = Cursor::Arrow;
  hot_id_ = 0;
  active_alive_ = false;
  text_edit_alive_ = false;
  frame_ids_.clear();
  item_log_.clear();
  duplicate_count_ = 0;
  first_duplicate_label_.clear();
  window_stack_.clear();
  wheel_consumed_ = false;
  std::fill(std::begin(key_taken_), std::end(key_taken_), false);
  has_next_window_rect_ = false;

  // The window under the mouse, from the rectangles of the windows drawn last frame: the top
  // layer first (tooltips are never hovered), then front to back within a layer.
  hovered_ = -1;
  for (int layer = kLayerPopup; layer >= kLayerDocked && hovered_ < 0; --layer) {
    for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
      const WindowState& w = windows_[static_cast<std::size_t>(*it)];
      if (w.layer == layer && w.last_frame + 1 == frame_ && !w.skip_drawing &&
          w.rect.contains(input.mouse_pos)) {
        hovered_ = *it;
        break;
      }
    }
  }

  // A press outside the open popups closes them, down to the popup it landed in; Escape
  // closes the top one.
  if (!popup_stack_.empty()) {
    std::size_t keep = popup_stack_.size();
    if (mouse_pressed(kMouseLeft) || mouse_pressed(kMouseRight)) {
      keep = 0;
      const Id over = hovered_window_id();
      for (std::size_t i = 0; i < popup_stack_.size(); ++i)
        if (popup_stack_[i].window != 0 && popup_stack_[i].window == over) keep = i + 1;
    } else if (key_pressed(Key::Escape)) {
      keep = popup_stack_.size() - 1;
    }
    closed_popups_.clear();
    for (std::size_t i = keep; i < popup_stack_.size(); ++i) closed_popups_.push_back(popup_stack_[i].id);
    popup_stack_.resize(keep);
  } else {
    closed_popups_.clear();
  }

  if (mouse_pressed(kMouseLeft) && hovered_ >= 0 && !windows_[static_cast<std::size_t>(hovered_)].no_bring_to_front)
    bring_to_front(hovered_);
}

void Context::end_frame() {
  assert(window_stack_.empty() && "end_window missing");
  while (!window_stack_.empty()) end_window_state();

  // A popup whose window was not begun this frame (its opener went away) closes.
  popup_stack_.erase(std::remove_if(popup_stack_.begin(), popup_stack_.end(),
                                    [&](const OpenPopup& p) {
                                      if (p.opened_frame == frame_) return false;
                                      const WindowState* w = find_window(p.window);
                                      return w == nullptr || w->last_frame != frame_;
                                    }),
                     popup_stack_.end());

  if (active_id_ != 0 && active_id_ != kVoidId && !active_alive_) active_id_ = 0;
  if (mouse_pressed(kMouseLeft) && active_id_ == 0) active_id_ = kVoidId;
  if (active_id_ == kVoidId && !mouse_down(kMouseLeft)) active_id_ = 0;
  if (text_edit.id != 0 && !text_edit_alive_) text_edit.id = 0;

  draw_data_.lists.clear();
  draw_data_.display_size = input.display_size;
  draw_data_.total_vertices = draw_data_.total_indices = 0;
  for (int layer = kLayerDocked; layer < kLayerCount; ++layer) {
    for (int index : order_) {
      const WindowState& w = windows_[static_cast<std::size_t>(index)];
      if (w.layer != layer || w.last_frame != frame_ || w.skip_drawing) continue;
      draw_data_.lists.push_back(&w.draw_list);
      draw_data_.total_vertices += w.draw_list.vertices.size();
      draw_data_.total_indices += w.draw_list.indices.size();
    }
  }

  input.text.clear();
  input.wheel = {};
  std::fill(std::begin(input.key_repeats), std::end(input.key_repeats), std::uint8_t{0});
}

void Context::pop_id() {
  if (id_stack_.size() > 1) id_stack_.pop_back();
}

void Context::log_item(std::string_view label, const Rect& rect) {
  if (!item_log_enabled) return;
  item_log_.push_back({std::string(label_display_text(label)), rect});
}

bool Context::register_item(Id id, std::string_view label) {
  if (item_log_enabled) last_label_.assign(label.data(), label.size());
  if (frame_ids_.insert(id)) return true;
  if (duplicate_count_++ == 0) {
    first_duplicate_label_.assign(label.data(), label.size());
#ifndef NDEBUG
    std::fprintf(stderr, "ui: duplicate id for label \"%s\" (use \"label##unique\" or push_id)\n",
                 first_duplicate_label_.c_str());
#endif
  }
  return false;
}

ItemInteraction Context::interact(Id id, const Rect& bb) {
  ItemInteraction r;
  const WindowState* w = current_window();
  const Rect clip = w ? w->draw_list.clip_rect()
                      : Rect{0.0f, 0.0f, input.display_size.x, input.display_size.y};
  const bool over = (w == nullptr || current() == hovered_) && bb.contains(input.mouse_pos) &&
                    clip.contains(input.mouse_pos);
  r.hovered = over && (active_id_ == 0 || active_id_ == id);
  if (r.hovered) hot_id_ = id;
  if (r.hovered && active_id_ == 0 && mouse_pressed(kMouseLeft)) {
    active_id_ = id;
    r.pressed = true;
  }
  if (active_id_ == id) {
    active_alive_ = true;
    if (mouse_released(kMouseLeft)) {
      r.released = true;
      r.clicked = over;
      active_id_ = 0;
    } else {
      r.held = mouse_down(kMouseLeft);
    }
  }
  return r;
}

Id Context::last_item_id() const {
  const WindowState* w = current_window();
  return w ? w->last_item_id : 0;
}

bool Context::is_item_hovered() const {
  const WindowState* w = current_window();
  if (w == nullptr || current() != hovered_) return false;
  if (active_id_ != 0 && active_id_ != w->last_item_id) return false;
  return w->last_item.contains(input.mouse_pos) && w->draw_list.clip_rect().contains(input.mouse_pos);
}

WindowState* Context::find_window(Id id) {
  for (WindowState& w : windows_)
    if (w.id == id) return &w;
  return nullptr;
}

const WindowState* Context::find_window(Id id) const {
  for (const WindowState& w : windows_)
    if (w.id == id) return &w;
  return nullptr;
}

bool Context::is_current_window_focused() const {
  const int cur = current();
  if (cur < 0) return false;
  const int layer = windows_[static_cast<std::size_t>(cur)].layer;
  for (auto it = order_.rbegin(); it != order_.rend(); ++it)
    if (windows_[static_cast<std::size_t>(*it)].layer == layer) return *it == cur;
  return false;
}

void Context::bring_window_to_front(Id id) {
  for (std::size_t i = 0; i < windows_.size(); ++i)
    if (windows_[i].id == id) bring_to_front(static_cast<int>(i));
}

bool Context::popup_closed_this_frame(Id id) const {
  return std::find(closed_popups_.begin(), closed_popups_.end(), id) != closed_popups_.end();
}

WindowState& Context::begin_window_state(Id id, Vec2 pos, Vec2 size, int layer) {
  int index = -1;
  for (std::size_t i = 0; i < windows_.size(); ++i)
    if (windows_[i].id == id) index = static_cast<int>(i);
  if (index < 0) {
    index = static_cast<int>(windows_.size());
    windows_.emplace_back();
    WindowState& w = windows_.back();
    w.id = id;
    w.pos = pos;
    w.size = size;
    order_.push_back(index);  // a new window opens in front
  }
  WindowState& w = windows_[static_cast<std::size_t>(index)];
  w.appearing = w.last_frame + 1 != frame_;
  w.last_frame = frame_;
  w.layer = layer;
  window_stack_.push_back({index, id_stack_});
  id_stack_.assign({kIdRootSeed, id});
  return w;
}

void Context::end_window_state() {
  if (window_stack_.empty()) return;
  id_stack_ = std::move(window_stack_.back().saved_id_stack);
  window_stack_.pop_back();
}

void Context::bring_to_front(int window) {
  for (std::size_t i = 0; i < order_.size(); ++i) {
    if (order_[i] != window) continue;
    order_.erase(order_.begin() + static_cast<std::ptrdiff_t>(i));
    order_.push_back(window);
    return;
  }
}

}  // namespace ui
