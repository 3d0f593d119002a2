// UTF-8 decoding and encoding for text drawing, measurement and the text field.
//
// The decoder follows the Unicode "maximal subpart" rule (Unicode 15, §3.9, U+FFFD
// substitution): an invalid or truncated sequence becomes one U+FFFD per maximal valid prefix,
// so a stray byte never swallows the characters after it. Overlong forms, surrogates
// (U+D800..U+DFFF) and values above U+10FFFF are invalid.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace ui {

constexpr std::uint32_t kReplacementCharacter = 0xFFFD;

// Decodes one code point starting at `p` (p < end) and advances `p` past it (by at least one
// byte). Invalid input yields kReplacementCharacter.
std::uint32_t utf8_decode(const char*& p, const char* end);

// Appends the UTF-8 encoding of `codepoint` to `out` (invalid code points as U+FFFD).
void utf8_append(std::string& out, std::uint32_t codepoint);

// The byte offset of the start of the code point before `offset` in `text` (0 at the start).
std::size_t utf8_previous(std::string_view text, std::size_t offset);

}  // namespace ui
