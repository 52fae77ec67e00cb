#pragma once
// Reading a text file line by line with a bound on the line's length: std::getline reads a line
// whole into memory whatever its length, so a reader of outside input that checks the length
// afterwards has already allocated it. BoundedLineReader reads blocks and never holds more than
// the limit and one block. Pure C++.

#include <cstddef>
#include <cstring>
#include <istream>
#include <string>

namespace teletwin {

class BoundedLineReader {
 public:
  // the block read from `in` at a time
  static constexpr size_t kBlockBytes = 256u << 10;

  // reads lines of `in` (borrowed) of at most max_bytes each
  BoundedLineReader(std::istream& in, size_t max_bytes) : in_(in), max_bytes_(max_bytes) {}

  // the next line into `line` (without its '\n'); false at the end of the input. A line longer
  // than max_bytes sets *too_long and returns true with `line` cut to max_bytes; at most one more
  // block of it has been read (the caller refuses the file).
  bool Next(std::string& line, bool* too_long) {
    *too_long = false;
    for (;;) {
      const char* begin = buf_.data() + pos_;
      const size_t left = buf_.size() - pos_;
      const void* nl = left ? std::memchr(begin, '\n', left) : nullptr;
      const size_t length = nl ? static_cast<size_t>(static_cast<const char*>(nl) - begin) : left;
      if (length > max_bytes_) {
        line.assign(begin, max_bytes_);
        *too_long = true;
        return true;
      }
      if (nl || (ended_ && left > 0)) {
        line.assign(begin, length);
        pos_ += nl ? length + 1 : length;
        return true;
      }
      if (ended_) return false;
      // keep the unfinished line, read the next block after it
      buf_.erase(0, pos_);
      pos_ = 0;
      const size_t had = buf_.size();
      buf_.resize(had + kBlockBytes);
      in_.read(buf_.data() + had, static_cast<std::streamsize>(kBlockBytes));
      const size_t got = static_cast<size_t>(in_.gcount());
      buf_.resize(had + got);
      if (got == 0 || in_.bad()) ended_ = true;
    }
  }

 private:
  std::istream& in_;
  size_t max_bytes_;
  std::string buf_;  // read, not yet returned from pos_ on
  size_t pos_ = 0;
  bool ended_ = false;
};

}  // namespace teletwin
