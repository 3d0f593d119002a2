// silclip — the one error type for unusable input.
//
// Every reader, validator and command throws InputError with a single line that says what is
// wrong and, where there is one, how to fix it. The command line prints what() on stderr and
// exits with status 2; nothing else is ever thrown on bad input.
#pragma once
#include <stdexcept>
#include <string>

namespace silclip {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& one_line) : std::runtime_error(one_line) {}
};

}  // namespace silclip
