// silclip — the one JSON object a command prints on stdout with --json (human text goes to
// stderr): indented, with any text that is not UTF-8 (a file name's bytes) replaced instead of
// throwing.
#pragma once
#include <cstdio>
#include <nlohmann/json.hpp>

namespace silclip {

inline void print_json(const nlohmann::ordered_json& j) {
  std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
}

}  // namespace silclip
