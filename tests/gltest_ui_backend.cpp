// The UI toolkit's GL 3 backend and GLFW platform layer on Mesa llvmpipe: scripted draw lists
// rendered into an offscreen target and read back (colours, top-left origin, scissor, text,
// callbacks, state restored, font re-upload on a content-scale change), the platform's
// no-lost-click queue and callback chaining, and `silclip ui-demo --screenshot`. Run under
// xvfb-run by ctest.
#include <gtest/gtest.h>

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <algorithm>
#include <vector>

#include "gl_context.h"
#include "io/image_io.h"
#include "render/offscreen_target.h"
#include "test_support.h"
#include "ui/backend_gl3.h"
#include "ui/context.h"
#include "ui/draw_list.h"
#include "ui/layout.h"
#include "ui/platform_glfw.h"
#include "ui/widgets.h"

namespace {

constexpr int kW = 160, kH = 100;
constexpr std::uint8_t kClear[3] = {10, 20, 30};

// A hidden window of its own, made current for each test and the previous context put back
// after (other GL test files keep objects in theirs).
GLFWwindow* ui_window() {
  static std::unique_ptr<silclip::GlfwSession> session;
  static GLFWwindow* win = nullptr;
  static bool tried = false;
  if (!tried) {
    tried = true;
    session = std::make_unique<silclip::GlfwSession>();
    std::string error;
    GLFWwindow* previous = glfwGetCurrentContext();
    win = silclip::open_gl_window(64, 64, "silclip ui gl tests", false, 0, &error);
    if (!win) std::fprintf(stderr, "no GL context: %s\n", error.c_str());
    if (previous) glfwMakeContextCurrent(previous);
  }
  return win;
}

struct Rgb {
  int r, g, b;
};

class UiBackend : public ::testing::Test {
 protected:
  void SetUp() override {
    GLFWwindow* win = ui_window();
    if (!win) GTEST_SKIP() << "no GL 3.3 context (run under xvfb-run -a)";
    previous_ = glfwGetCurrentContext();
    glfwMakeContextCurrent(win);
    std::string error;
    ASSERT_TRUE(renderer.init(&error)) << error;
    target = silclip::create_offscreen_target(kW, kH);
  }
  void TearDown() override {
    if (!ui_window()) return;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    silclip::destroy_offscreen_target(target);
    renderer.shutdown();
    glfwMakeContextCurrent(previous_);
  }

  // Clears the target and draws `lists` over a kW × kH display; keeps the pixels, top row first.
  void draw(const std::vector<const ui::DrawList*>& lists) {
    ui::DrawData dd;
    dd.lists = lists;
    dd.display_size = {static_cast<float>(kW), static_cast<float>(kH)};
    silclip::bind_offscreen_target(target);
    glClearColor(kClear[0] / 255.0f, kClear[1] / 255.0f, kClear[2] / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    renderer.render(dd, kW, kH);
    glFinish();
    pixels = silclip::flip_rows(silclip::read_rgba(target), kW, kH, 4);
  }
  // Pixel (x, y), y down from the top.
  Rgb at(int x, int y) const {
    const std::uint8_t* p = &pixels[4 * (static_cast<std::size_t>(y) * kW + x)];
    return {p[0], p[1], p[2]};
  }
  bool is_clear(int x, int y) const {
    const Rgb c = at(x, y);
    return c.r == kClear[0] && c.g == kClear[1] && c.b == kClear[2];
  }
  static bool near(Rgb a, Rgb b, int tol = 2) {
    return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
  }
  // A draw list over the whole display, sampling the renderer's font texture at white_uv.
  void reset(ui::DrawList& dl, ui::Vec2 white_uv = {0.5f, 0.5f}) {
    dl.reset(ui::Gl3Renderer::texture_id(renderer.font_texture()), white_uv,
             {0.0f, 0.0f, static_cast<float>(kW), static_cast<float>(kH)});
  }

  ui::Gl3Renderer renderer;
  silclip::OffscreenTarget target;
  std::vector<std::uint8_t> pixels;
  GLFWwindow* previous_ = nullptr;
};

::testing::AssertionResult rgb_is(Rgb got, Rgb want) {
  if (std::abs(got.r - want.r) <= 2 && std::abs(got.g - want.g) <= 2 && std::abs(got.b - want.b) <= 2)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << got.r << ", " << got.g << ", " << got.b << ") instead of ("
                                       << want.r << ", " << want.g << ", " << want.b << ")";
}

}  // namespace

// Before update_font uploads an atlas the font texture is one opaque texel, so untextured
// shapes (any uv) draw in their vertex colour: red stays red (no r/b swap), the rectangle is
// where y-down coordinates put it (no flip), and pixels two away from its edges (past the
// antialiasing fringe) keep the clear colour.
TEST_F(UiBackend, FilledRectHasItsColourInsideAndTheClearColourOutside) {
  ui::DrawList dl;
  reset(dl);
  dl.add_rect_filled({20.0f, 10.0f, 60.0f, 40.0f}, ui::rgba(200, 40, 30));
  dl.finish();
  draw({&dl});
  EXPECT_TRUE(rgb_is(at(40, 25), {200, 40, 30}));
  EXPECT_TRUE(rgb_is(at(21, 11), {200, 40, 30}));
  EXPECT_TRUE(rgb_is(at(58, 38), {200, 40, 30}));
  for (const auto& p : {std::pair{40, 7}, std::pair{40, 42}, std::pair{17, 25}, std::pair{62, 25},
                        std::pair{40, kH - 25}, std::pair{kW - 40, 25}})
    EXPECT_TRUE(is_clear(p.first, p.second)) << p.first << ", " << p.second;
}

// Straight-alpha blending: half-transparent white over the clear colour gives their mean.
TEST_F(UiBackend, VertexAlphaBlendsOverTheFramebuffer) {
  ui::DrawList dl;
  reset(dl);
  dl.add_rect_filled({20.0f, 10.0f, 60.0f, 40.0f}, ui::rgba(255, 255, 255, 128));
  dl.finish();
  draw({&dl});
  const Rgb c = at(40, 25);
  EXPECT_TRUE(near(c, {(255 * 128 + kClear[0] * 127) / 255, (255 * 128 + kClear[1] * 127) / 255,
                       (255 * 128 + kClear[2] * 127) / 255}));
}

// A command's clip rectangle is a scissor box: pixels outside keep the clear colour, on both
// axes (so the y flip to GL's bottom-left origin is right), and an empty clip draws nothing.
TEST_F(UiBackend, ScissorClipsEachCommand) {
  const Rgb colour{40, 200, 90};
  ui::DrawList dl;
  reset(dl);
  dl.push_clip_rect({30.0f, 0.0f, static_cast<float>(kW), 20.0f});  // right of x 30, above y 20
  dl.add_rect_filled({10.0f, 10.0f, 60.0f, 40.0f}, ui::rgba(40, 200, 90));
  dl.pop_clip_rect();
  dl.push_clip_rect({100.0f, 50.0f, 100.0f, 90.0f});  // empty
  dl.add_rect_filled({90.0f, 40.0f, 150.0f, 95.0f}, ui::rgba(40, 200, 90));
  dl.pop_clip_rect();
  dl.finish();
  ASSERT_GE(dl.commands.size(), 2u);
  draw({&dl});
  EXPECT_TRUE(rgb_is(at(30, 15), colour));
  EXPECT_TRUE(rgb_is(at(45, 19), colour));
  EXPECT_TRUE(is_clear(29, 15));
  EXPECT_TRUE(is_clear(45, 20));
  EXPECT_TRUE(is_clear(45, 30));
  EXPECT_TRUE(rgb_is(at(58, 12), colour));
  for (int y = 40; y < 95; y += 5)
    for (int x = 90; x < 150; x += 5) ASSERT_TRUE(is_clear(x, y)) << x << ", " << y;
}

// render() leaves the GL state as it found it.
TEST_F(UiBackend, RenderRestoresTheStateItChanges) {
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glBlendFunc(GL_ONE, GL_ZERO);
  glUseProgram(0);
  glBindVertexArray(0);
  glScissor(1, 2, 3, 4);
  ui::DrawList dl;
  reset(dl);
  dl.add_rect_filled({20.0f, 10.0f, 60.0f, 40.0f}, ui::rgba(200, 40, 30));
  dl.finish();
  draw({&dl});
  EXPECT_FALSE(glIsEnabled(GL_SCISSOR_TEST));
  EXPECT_FALSE(glIsEnabled(GL_BLEND));
  EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
  GLint v = -1, box[4] = {};
  glGetIntegerv(GL_CURRENT_PROGRAM, &v);
  EXPECT_EQ(v, 0);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &v);
  EXPECT_EQ(v, 0);
  glGetIntegerv(GL_BLEND_SRC_RGB, &v);
  EXPECT_EQ(v, GL_ONE);
  glGetIntegerv(GL_SCISSOR_BOX, box);
  EXPECT_EQ(box[0], 1);
  EXPECT_EQ(box[3], 4);
  glDisable(GL_DEPTH_TEST);
}

// Text from the uploaded atlas: glyph pixels inside the text's box, none outside it, and not
// a solid block (the glyphs' shapes, so the atlas was sampled, not the white texel).
TEST_F(UiBackend, TextDrawsInsideItsBox) {
  ui::Context ctx;
  ctx.input.display_size = {static_cast<float>(kW), static_cast<float>(kH)};
  ctx.begin_frame();
  renderer.update_font(ctx);
  ASSERT_EQ(ctx.font_texture, ui::Gl3Renderer::texture_id(renderer.font_texture()));
  ui::DrawList dl;
  dl.reset(ctx.font_texture, ctx.font().white_uv(), {0.0f, 0.0f, static_cast<float>(kW), static_cast<float>(kH)});
  const char* label = "Hello GL";
  dl.add_text(ctx.font(), {12.0f, 30.0f}, ui::rgba(255, 255, 255), label);
  dl.finish();
  ctx.end_frame();
  draw({&dl});
  const ui::Vec2 size = ctx.font().text_size(label);
  const int x0 = 12, y0 = 30, x1 = 12 + static_cast<int>(size.x) + 1, y1 = 30 + static_cast<int>(size.y) + 1;
  int inside = 0, outside = 0, bright = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool in = x >= x0 - 1 && x < x1 + 1 && y >= y0 - 1 && y < y1 + 1;
      if (is_clear(x, y)) continue;
      (in ? inside : outside) += 1;
      bright += at(x, y).g > 200;
    }
  const int area = (x1 - x0) * (y1 - y0);
  EXPECT_EQ(outside, 0);
  EXPECT_GT(inside, area / 20) << "of " << area;
  EXPECT_LT(inside, area * 3 / 4) << "of " << area;
  EXPECT_GT(bright, 20);  // crisp: many glyph pixels at full coverage
}

namespace {

struct CallbackRecord {
  int calls = 0;
  ui::Rect clip;
  GLint scissor_box[4] = {};
  bool scissor_enabled = false;
};

// Records what it was called with, fills its scissor box with blue, and leaves the GL state
// changed (no program, no VAO, no blending), which the renderer must undo for what follows.
void record_callback(const ui::DrawList&, const ui::DrawCommand& cmd) {
  auto* r = static_cast<CallbackRecord*>(cmd.user_data);
  ++r->calls;
  r->clip = cmd.clip;
  glGetIntegerv(GL_SCISSOR_BOX, r->scissor_box);
  r->scissor_enabled = glIsEnabled(GL_SCISSOR_TEST);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glUseProgram(0);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace

TEST_F(UiBackend, CallbackIsCalledWithItsClipRectAndTheStateComesBack) {
  CallbackRecord rec;
  ui::DrawList dl;
  reset(dl);
  dl.push_clip_rect({10.0f, 20.0f, 50.0f, 60.0f});
  dl.add_callback(record_callback, &rec);
  dl.pop_clip_rect();
  // Drawn after the callback: half-transparent red, clipped to the right half.
  dl.push_clip_rect({80.0f, 0.0f, static_cast<float>(kW), static_cast<float>(kH)});
  dl.add_rect_filled({70.0f, 30.0f, 120.0f, 70.0f}, ui::rgba(255, 0, 0, 128));
  dl.pop_clip_rect();
  dl.finish();
  draw({&dl});
  ASSERT_EQ(rec.calls, 1);
  EXPECT_TRUE(rec.clip == (ui::Rect{10.0f, 20.0f, 50.0f, 60.0f}));
  EXPECT_TRUE(rec.scissor_enabled);
  EXPECT_EQ(rec.scissor_box[0], 10);
  EXPECT_EQ(rec.scissor_box[1], kH - 60);  // GL's bottom-left origin
  EXPECT_EQ(rec.scissor_box[2], 40);
  EXPECT_EQ(rec.scissor_box[3], 40);
  // The callback's clear stayed inside its clip rectangle.
  EXPECT_TRUE(rgb_is(at(10, 20), {0, 0, 255}));
  EXPECT_TRUE(rgb_is(at(49, 59), {0, 0, 255}));
  EXPECT_TRUE(is_clear(9, 30));
  EXPECT_TRUE(is_clear(30, 60));
  // The rectangle after it was drawn with the renderer's program, blending and scissor.
  EXPECT_TRUE(rgb_is(at(100, 50), {(255 * 128 + kClear[0] * 127) / 255, (kClear[1] * 127) / 255,
                                   (kClear[2] * 127) / 255}));
  EXPECT_TRUE(is_clear(75, 50));
}

// The context rebuilds its font when the content scale changes; update_font uploads the new
// atlas into the same texture (draw lists holding the id stay valid), and only then.
TEST_F(UiBackend, FontAtlasIsUploadedAgainAfterAContentScaleChange) {
  ui::Context ctx;
  ctx.input.display_size = {static_cast<float>(kW), static_cast<float>(kH)};
  auto frame = [&] {
    ctx.begin_frame();
    renderer.update_font(ctx);
    ctx.end_frame();
  };
  auto texture_width = [&] {
    GLint w = 0;
    glBindTexture(GL_TEXTURE_2D, renderer.font_texture());
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    glBindTexture(GL_TEXTURE_2D, 0);
    return w;
  };
  frame();
  EXPECT_EQ(renderer.font_uploads(), 1);
  const ui::TextureId id = ctx.font_texture;
  const int width1 = ctx.font().atlas_width(), height1 = ctx.font().atlas_height();
  EXPECT_EQ(texture_width(), width1);
  frame();
  EXPECT_EQ(renderer.font_uploads(), 1);  // same scale: nothing to upload

  ctx.input.content_scale = 2.0f;
  frame();
  EXPECT_EQ(renderer.font_uploads(), 2);
  EXPECT_EQ(ctx.font_texture, id);
  EXPECT_EQ(texture_width(), ctx.font().atlas_width());
  EXPECT_GT(ctx.font().atlas_width() * ctx.font().atlas_height(), width1 * height1);  // glyphs twice the size
  frame();
  EXPECT_EQ(renderer.font_uploads(), 2);
}

// A press and its release that arrive between the same two frames: the UI sees the button
// down for one frame and up the next, so the click is not lost; a button gets its click.
namespace {

// One frame of the platform's input into ctx on a 400 x 300 display: `body` inside the
// 300 x 200 window `title`.
void platform_frame(ui::GlfwPlatform& platform, ui::Context& ctx, const char* title,
                    const std::function<void()>& body) {
  platform.new_frame();
  ctx.input.display_size = {400.0f, 300.0f};
  ctx.begin_frame();
  ui::begin_window(ctx, title, {0.0f, 0.0f}, {300.0f, 200.0f});
  body();
  ui::end_window(ctx);
  ctx.end_frame();
}

}  // namespace

TEST_F(UiBackend, PlatformKeepsAPressAndReleaseBetweenTwoFrames) {
  ui::Context ctx;
  ui::GlfwPlatform platform;
  platform.install(ui_window(), &ctx);
  ctx.input.mouse_pos = {30.0f, 45.0f};
  int clicks = 0;
  ui::Rect button_rect;
  auto frame = [&] {
    platform_frame(platform, ctx, "Platform", [&] {
      clicks += ui::button(ctx, "Press me");
      button_rect = ctx.current_window()->last_item;
    });
  };
  frame();
  ctx.input.mouse_pos = {(button_rect.x0 + button_rect.x1) * 0.5f, (button_rect.y0 + button_rect.y1) * 0.5f};
  frame();
  platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
  platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0);
  frame();
  EXPECT_TRUE(ctx.mouse_down(ui::kMouseLeft));
  EXPECT_TRUE(ctx.mouse_pressed(ui::kMouseLeft));
  EXPECT_EQ(clicks, 0);
  frame();
  EXPECT_FALSE(ctx.mouse_down(ui::kMouseLeft));
  EXPECT_TRUE(ctx.mouse_released(ui::kMouseLeft));
  EXPECT_EQ(clicks, 1);

  // Two clicks between two frames are two clicks (over four frames).
  for (int i = 0; i < 2; ++i) {
    platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
    platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0);
  }
  for (int i = 0; i < 4; ++i) frame();
  EXPECT_EQ(clicks, 3);

  // Keys likewise; a repeat is a press of the key still held.
  platform.on_key(GLFW_KEY_BACKSPACE, 0, GLFW_PRESS, 0);
  platform.on_key(GLFW_KEY_BACKSPACE, 0, GLFW_RELEASE, 0);
  frame();
  EXPECT_TRUE(ctx.key_pressed(ui::Key::Backspace));
  frame();
  EXPECT_FALSE(ctx.key_down(ui::Key::Backspace));
  platform.on_key(GLFW_KEY_ENTER, 0, GLFW_PRESS, 0);
  frame();
  EXPECT_TRUE(ctx.key_pressed(ui::Key::Enter));
  frame();
  EXPECT_FALSE(ctx.key_pressed(ui::Key::Enter)) << "held";
  platform.on_key(GLFW_KEY_ENTER, 0, GLFW_REPEAT, 0);
  frame();
  EXPECT_TRUE(ctx.key_down(ui::Key::Enter));
  EXPECT_TRUE(ctx.key_pressed(ui::Key::Enter));
  platform.on_key(GLFW_KEY_ENTER, 0, GLFW_RELEASE, 0);
  frame();

  // Modifiers from the modifier keys themselves and from other events' mods; typed text.
  // (Queued with the other events: a frame sees them in order.)
  platform.on_key(GLFW_KEY_LEFT_CONTROL, 0, GLFW_PRESS, 0);
  platform.new_frame();
  EXPECT_TRUE(ctx.input.ctrl);
  platform.on_key(GLFW_KEY_LEFT_CONTROL, 0, GLFW_RELEASE, GLFW_MOD_CONTROL);
  platform.new_frame();
  EXPECT_FALSE(ctx.input.ctrl);
  platform.on_mouse_button(GLFW_MOUSE_BUTTON_RIGHT, GLFW_PRESS, GLFW_MOD_SHIFT);
  platform.new_frame();
  EXPECT_TRUE(ctx.input.shift);
  EXPECT_FALSE(ctx.input.mouse_down[ui::kMouseRight]) << "one event that acts a frame: the press follows";
  platform.new_frame();
  EXPECT_TRUE(ctx.input.mouse_down[ui::kMouseRight]);
  platform.on_char(0xE9);  // é: queued, it is the next frame's text
  EXPECT_EQ(ctx.input.text, "");
  platform.new_frame();
  EXPECT_EQ(ctx.input.text, "\xc3\xa9");
  ctx.input.text.clear();
  platform.on_scroll(0.0, -2.0);
  EXPECT_EQ(ctx.input.wheel.y, -2.0f);

  // Leaving the window sends the mouse far away, but not during a drag.
  platform.on_mouse_button(GLFW_MOUSE_BUTTON_RIGHT, GLFW_RELEASE, 0);
  platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
  frame();
  ctx.input.mouse_pos = {10.0f, 10.0f};
  platform.on_cursor_enter(0);
  EXPECT_EQ(ctx.input.mouse_pos.x, 10.0f);
  platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0);
  frame();
  frame();  // (Shift's release came first: the press waited a frame behind it)
  ASSERT_FALSE(platform.input_queued());
  platform.on_cursor_enter(0);
  EXPECT_LT(ctx.input.mouse_pos.x, -1e29f);

  // The forced content scale wins over the monitor's.
  platform.force_content_scale(1.5f);
  platform.new_frame();
  EXPECT_EQ(ctx.input.content_scale, 1.5f);
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(ui_window(), &fw, &fh);
  EXPECT_EQ(ctx.input.display_size.x, static_cast<float>(fw));
  EXPECT_EQ(ctx.input.display_size.y, static_cast<float>(fh));
  platform.uninstall();
  EXPECT_FALSE(static_cast<bool>(ctx.get_clipboard_text));
}

// Typing that one slow frame receives whole keeps its order: "ab", Backspace, "c", Enter edits
// a field to "ac" and commits it (characters and key changes never share a frame).
TEST_F(UiBackend, PlatformKeepsTheOrderOfCharactersAndKeys) {
  ui::Context ctx;
  ui::GlfwPlatform platform;
  platform.install(ui_window(), &ctx);
  std::string value = "old";
  ui::Rect field;
  auto frame = [&] {
    platform_frame(platform, ctx, "Typing", [&] {
      ui::input_text(ctx, "name", &value);
      field = ctx.current_window()->last_item;
    });
  };
  ctx.input.mouse_pos = {5.0f, 5.0f};
  frame();
  ctx.input.mouse_pos = {field.x0 + 4.0f, (field.y0 + field.y1) * 0.5f};
  platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
  platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0);
  for (int i = 0; i < 3; ++i) frame();
  ASSERT_NE(ctx.text_edit.id, 0u) << "the click opened the field for typing";

  platform.on_char('a');
  platform.on_char('b');
  platform.on_key(GLFW_KEY_BACKSPACE, 0, GLFW_PRESS, 0);
  platform.on_key(GLFW_KEY_BACKSPACE, 0, GLFW_RELEASE, 0);
  platform.on_char('c');
  platform.on_key(GLFW_KEY_ENTER, 0, GLFW_PRESS, 0);
  platform.on_key(GLFW_KEY_ENTER, 0, GLFW_RELEASE, 0);
  for (int i = 0; i < 8; ++i) frame();
  EXPECT_EQ(value, "ac");
  EXPECT_EQ(ctx.text_edit.id, 0u) << "Enter committed";

  // Typing, then Ctrl+V, all in one poll, Ctrl let go before the next frames: the typed text is
  // not dropped as if Ctrl were held, and the paste happens with Ctrl down.
  auto open_field = [&] {
    ctx.input.mouse_pos = {field.x0 + 4.0f, (field.y0 + field.y1) * 0.5f};
    platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
    platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0);
    for (int i = 0; i < 3; ++i) frame();
    ASSERT_NE(ctx.text_edit.id, 0u);
  };
  glfwSetClipboardString(ui_window(), "XY");
  open_field();
  platform.on_char('a');
  platform.on_char('b');
  platform.on_key(GLFW_KEY_LEFT_CONTROL, 0, GLFW_PRESS, 0);
  platform.on_key(GLFW_KEY_V, 0, GLFW_PRESS, GLFW_MOD_CONTROL);
  platform.on_key(GLFW_KEY_V, 0, GLFW_RELEASE, GLFW_MOD_CONTROL);
  platform.on_key(GLFW_KEY_LEFT_CONTROL, 0, GLFW_RELEASE, GLFW_MOD_CONTROL);
  platform.on_key(GLFW_KEY_ENTER, 0, GLFW_PRESS, 0);
  platform.on_key(GLFW_KEY_ENTER, 0, GLFW_RELEASE, 0);
  for (int i = 0; i < 10; ++i) frame();
  EXPECT_EQ(value, "abXY");

  // A held letter: its repeats bring only characters, all taken by the next frame.
  open_field();
  platform.on_key(GLFW_KEY_A, 0, GLFW_PRESS, 0);
  platform.on_char('a');
  for (int i = 0; i < 19; ++i) {
    platform.on_key(GLFW_KEY_A, 0, GLFW_REPEAT, 0);
    platform.on_char('a');
  }
  platform.on_key(GLFW_KEY_A, 0, GLFW_RELEASE, 0);
  platform.new_frame();
  EXPECT_EQ(ctx.input.text, std::string(20, 'a'));
  EXPECT_FALSE(platform.input_queued()) << "nothing left for later frames";
  ctx.input.text.clear();

  // A held Backspace: every repeat one poll delivers deletes in the next frame, and none is left
  // to go on deleting once the key is up (repeats are counted, not queued as release + press,
  // which would delete one per two frames).
  for (char ch : std::string("abcdefgh")) platform.on_char(static_cast<unsigned char>(ch));
  frame();  // replaces the selected text
  platform.on_key(GLFW_KEY_BACKSPACE, 0, GLFW_PRESS, 0);
  frame();  // "abcdefg"
  for (int i = 0; i < 4; ++i) platform.on_key(GLFW_KEY_BACKSPACE, 0, GLFW_REPEAT, 0);
  platform.on_key(GLFW_KEY_BACKSPACE, 0, GLFW_RELEASE, 0);
  frame();  // the four repeats: "abc"
  EXPECT_EQ(ctx.key_presses(ui::Key::Backspace), 4);
  frame();  // the release
  EXPECT_FALSE(ctx.key_down(ui::Key::Backspace));
  EXPECT_FALSE(platform.input_queued());
  platform.on_key(GLFW_KEY_ENTER, 0, GLFW_PRESS, 0);
  platform.on_key(GLFW_KEY_ENTER, 0, GLFW_RELEASE, 0);
  for (int i = 0; i < 3; ++i) frame();
  EXPECT_EQ(value, "abc");

  // A held Left, then Backspace, in one poll: Backspace deletes where the repeat put the cursor.
  open_field();
  for (char ch : std::string("abcd")) platform.on_char(static_cast<unsigned char>(ch));
  frame();
  platform.on_key(GLFW_KEY_LEFT, 0, GLFW_PRESS, 0);
  frame();  // the cursor before "d"
  platform.on_key(GLFW_KEY_LEFT, 0, GLFW_REPEAT, 0);
  platform.on_key(GLFW_KEY_BACKSPACE, 0, GLFW_PRESS, 0);
  platform.on_key(GLFW_KEY_BACKSPACE, 0, GLFW_RELEASE, 0);
  platform.on_key(GLFW_KEY_LEFT, 0, GLFW_RELEASE, 0);
  platform.on_key(GLFW_KEY_ENTER, 0, GLFW_PRESS, 0);
  platform.on_key(GLFW_KEY_ENTER, 0, GLFW_RELEASE, 0);
  for (int i = 0; i < 8; ++i) frame();
  EXPECT_EQ(value, "acd") << "the repeat moved the cursor before 'c', then Backspace took 'b'";

  // A repeat of a key whose press was lost (it went down in another window) is a press.
  platform.on_key(GLFW_KEY_HOME, 0, GLFW_REPEAT, 0);
  platform.on_key(GLFW_KEY_HOME, 0, GLFW_REPEAT, 0);
  frame();
  EXPECT_TRUE(ctx.key_down(ui::Key::Home));
  EXPECT_EQ(ctx.key_presses(ui::Key::Home), 1);
  platform.on_key(GLFW_KEY_HOME, 0, GLFW_RELEASE, 0);
  frame();
  EXPECT_FALSE(ctx.key_down(ui::Key::Home));
  open_field();

  // A click outside the field after typing: what was typed before it is committed, what comes
  // after it is not part of the value.
  platform.on_char('z');
  ctx.input.mouse_pos = {field.x1 + 40.0f, field.y1 + 60.0f};
  platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
  platform.on_char('q');
  platform.on_mouse_button(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE, 0);
  for (int i = 0; i < 6; ++i) frame();
  EXPECT_EQ(value, "z") << "the selected text replaced by the character typed before the click";
  platform.uninstall();
}

namespace {
int g_previous_calls = 0;
void previous_mouse_button(GLFWwindow*, int, int, int) { ++g_previous_calls; }
}  // namespace

// The application's callback installed before the platform still runs (after the platform's),
// and comes back on uninstall; the clipboard hooks reach GLFW's clipboard.
TEST_F(UiBackend, PlatformChainsThePreviousCallbacks) {
  GLFWwindow* win = ui_window();
  glfwSetMouseButtonCallback(win, previous_mouse_button);
  ui::Context ctx;
  ui::GlfwPlatform platform;
  platform.install(win, &ctx);
  // What GLFW would call on a click (taken out and put back).
  GLFWmousebuttonfun installed = glfwSetMouseButtonCallback(win, nullptr);
  glfwSetMouseButtonCallback(win, installed);
  ASSERT_NE(installed, nullptr);
  ASSERT_NE(installed, &previous_mouse_button);
  g_previous_calls = 0;
  installed(win, GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
  EXPECT_EQ(g_previous_calls, 1);
  platform.new_frame();
  EXPECT_TRUE(ctx.input.mouse_down[ui::kMouseLeft]);

  ASSERT_TRUE(static_cast<bool>(ctx.set_clipboard_text));
  ctx.set_clipboard_text("silclip clipboard");
  EXPECT_EQ(ctx.get_clipboard_text(), "silclip clipboard");

  platform.uninstall();
  EXPECT_EQ(glfwSetMouseButtonCallback(win, nullptr), &previous_mouse_button);
}

// `silclip ui-demo --screenshot`: a PNG of the requested size, opaque, covered by the docked
// panels under the menu bar (no clear colour shows), with text and the image panel's colours;
// also at content scale 2 (bigger font, same image size).
TEST(UiDemo, ScreenshotIsAPngOfTheRequestedSize) {
  const std::string dir = silclip_test::temp_dir("ui_demo_shot");
  std::size_t bright_at[2] = {0, 0};
  int run = 0;
  for (const char* scale : {"1", "2"}) {
    const std::string path = dir + "/demo" + scale + ".png";
    const auto r = silclip_test::run_silclip("ui-demo --screenshot " + path + " --size 640x400 --scale " + scale);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const silclip::ImageRGBA8 img = silclip::read_image_rgba8(path);
    ASSERT_EQ(img.width, 640);
    ASSERT_EQ(img.height, 400);
    // The clear colour (59, 64, 74) shows nowhere: the dock covers the display below the bar.
    std::size_t clear = 0, bright = 0, opaque = 0;
    std::vector<std::uint32_t> colours;
    for (std::size_t i = 0; i < img.pixels.size(); i += 4) {
      const std::uint8_t* p = &img.pixels[i];
      opaque += p[3] == 255;
      clear += std::abs(p[0] - 59) + std::abs(p[1] - 64) + std::abs(p[2] - 74) <= 3;
      bright += p[0] > 200 && p[1] > 200 && p[2] > 200;
      colours.push_back(static_cast<std::uint32_t>(p[0]) | p[1] << 8 | p[2] << 16);
    }
    std::sort(colours.begin(), colours.end());
    const std::size_t distinct = static_cast<std::size_t>(std::unique(colours.begin(), colours.end()) - colours.begin());
    EXPECT_EQ(opaque, img.pixels.size() / 4) << "scale " << scale;
    EXPECT_LT(clear, img.pixels.size() / 4 / 100) << "scale " << scale;
    EXPECT_GT(distinct, 500u) << "text antialiasing and the image panel's ramps; scale " << scale;
    bright_at[run++] = bright;
    EXPECT_GT(bright, 500u) << "scale " << scale;
  }
  EXPECT_NE(bright_at[0], bright_at[1]) << "the content scale changes what is drawn";
}
