#pragma once
// Reading a text file line by line with a bound on the line's length: std::getline reads a line
// whole into memory whatever its length, so a reader of outside input that checks the length
// afterwards has already allocated it. BoundedLineReader reads blocks and never holds more than
// the limit and one block (at most 256 KiB). Pure C++.

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <istream>
#include <string>

namespace teletwin {

class BoundedLineReader {
 public:
  // the blocks read from `in`: the first of kFirstBlockBytes, each next one twice the last, up to
  // kBlockBytes (a small file costs a small buffer)
  static constexpr size_t kFirstBlockBytes = 4096;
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
      buf_.resize(had + block_);
      in_.read(buf_.data() + had, static_cast<std::streamsize>(block_));
      const size_t got = static_cast<size_t>(in_.gcount());
      buf_.resize(had + got);
      if (got == 0 || in_.bad()) ended_ = true;
      block_ = std::min(2 * block_, kBlockBytes);
    }
  }

 private:
  std::istream& in_;
  size_t max_bytes_;
  std::string buf_;  // read, not yet returned from pos_ on
  size_t pos_ = 0;
  size_t block_ = kFirstBlockBytes;  // the next read's size
  bool ended_ = false;
};

}  // namespace teletwin
