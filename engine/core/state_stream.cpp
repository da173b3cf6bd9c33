#include "state_stream.hpp"

namespace polydem {

std::size_t StateWriter::begin_block(const std::string& name) {
  put(name);
  const std::size_t handle = bytes_.size();
  put<std::uint64_t>(0);  // the length, patched by end_block
  return handle;
}

void StateWriter::end_block(std::size_t handle) {
  const std::uint64_t length = bytes_.size() - handle - sizeof(std::uint64_t);
  std::memcpy(&bytes_[handle], &length, sizeof length);
}

const char* StateReader::take(std::size_t n) {
  if (n > end_ - at_)
    throw StateError(what_ + ": ends early (wanted " + std::to_string(n) + " more bytes at offset " +
                     std::to_string(at_) + ", " + std::to_string(end_ - at_) + " left)");
  const char* p = data_ + at_;
  at_ += n;
  return p;
}

std::size_t StateReader::count(std::size_t unit) {
  const auto n = get<std::uint64_t>();
  if (unit > 0 && n > (end_ - at_) / unit)
    throw StateError(what_ + ": a length of " + std::to_string(n) + " at offset " + std::to_string(at_) +
                     " is more than the data left");
  return static_cast<std::size_t>(n);
}

StateReader StateReader::any_block(std::string& name) {
  get(name);
  const std::size_t length = count(1);
  const std::size_t begin = at_;
  take(length);
  return StateReader(data_, begin, begin + length, what_ + ", block '" + name + "'");
}

StateReader StateReader::block(const std::string& name) {
  std::string found;
  StateReader inner = any_block(found);
  if (found != name) throw StateError(what_ + ": expected block '" + name + "', found '" + found + "'");
  return inner;
}

void StateReader::expect_end() const {
  if (at_ != end_)
    throw StateError(what_ + ": " + std::to_string(end_ - at_) + " bytes left unread (written by another version?)");
}

}  // namespace polydem
