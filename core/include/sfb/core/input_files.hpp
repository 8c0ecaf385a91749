#pragma once
// The files this process has read its input from. Every reader records the file it opens, and
// an output that is the same file as one of them is refused (schema::check_can_write), even
// with --force: `tool --force in.h5 -o in.h5` would otherwise replace its own input.
#include <string>

namespace sfb {

// Records `path` as an input; InputError if it is a folder (a stream would open it and then
// read nothing, and the reader would blame the content).
void record_input_file(const std::string& path);
// Whether `path` is (std::filesystem::equivalent to) a file recorded so far.
bool is_input_file(const std::string& path);

}  // namespace sfb
