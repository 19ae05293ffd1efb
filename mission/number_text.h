// Numbers as the program's files and messages print them.
#pragma once

#include <string>

namespace unthrottled {

/// Shortest decimal text that reads back to the same double (std::to_chars).
std::string number_text(double value);

}  // namespace unthrottled
