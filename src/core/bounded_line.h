#pragma once
// Reading a text file line by line with a bound on the line's length: std::getline reads a line
// whole into memory whatever its length, so a reader of outside input that checks the length
// afterwards has already allocated it. GetBoundedLine stops at max_bytes. Pure C++.

#include <istream>
#include <string>

namespace teletwin {

// reads the next line of `in` into `line` (without its '\n'), keeping at most max_bytes of it;
// false at the end of the input (nothing read). A longer line sets *too_long, and `line` holds its
// first max_bytes bytes (the rest is not read: the caller refuses the file).
inline bool GetBoundedLine(std::istream& in, std::string& line, size_t max_bytes, bool* too_long) {
  line.clear();
  *too_long = false;
  std::streambuf* buf = in.rdbuf();
  if (!buf || !in.good()) return false;
  for (;;) {
    const int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return !line.empty();
    }
    if (c == '\n') return true;
    if (line.size() >= max_bytes) {
      *too_long = true;
      return true;
    }
    line.push_back(static_cast<char>(c));
  }
}

}  // namespace teletwin
