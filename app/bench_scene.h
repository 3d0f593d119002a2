// silclip bench --scene: view-adaptive silhouette clipping measured over a scene of translated
// copies of one model seen along a camera path (bench_scene.cpp).
#pragma once
#include "commands.h"

namespace silclip {

// `args` as cmd_bench received them, "--scene" among them; exit status 0, InputError for bad
// usage (one line, before any window opens).
int bench_scene(const Args& args);

}  // namespace silclip
