#pragma once
// Checks, before dlopen, that a plugin file's ELF layout lies within the file:
// the dynamic loader maps the program headers' file ranges, and touching a
// page of a mapping past the end of a truncated file raises SIGBUS, which no
// error handling can catch.
#include <string>

namespace hierarch {

/// Empty when the file is not an ELF file at all (dlopen then explains why it
/// cannot load it), cannot be opened (likewise), or is a well-formed ELF file
/// of this machine's class whose headers and segments all lie within the file.
/// Otherwise what is wrong, e.g. "truncated: segment 2 ends at byte 81920, the
/// file has 40000 bytes".
std::string elfLayoutProblem(const std::string& path);

}  // namespace hierarch
