#include "checkpoint_format.hpp"

#include <cstring>

#include "../core/fnv1a.hpp"
#include "core/state_stream.hpp"

namespace polydem {
namespace {

constexpr std::uint32_t kByteOrderMark = 0x01020304;

template <class T>
void append(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <class T>
T read_at(const std::string& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

}  // namespace

std::uint64_t payload_checksum(const std::string& payload) {
  // Against damage (a torn or cut-short write, a flipped bit), not tampering.
  Fnv1a h;
  h.add(payload);
  return h.value();
}

std::string seal_checkpoint(const std::string& payload) {
  std::string out(kCheckpointMagic, sizeof kCheckpointMagic);
  append(out, kCheckpointFormat);
  append(out, kByteOrderMark);
  append<std::uint64_t>(out, payload.size());
  append(out, payload_checksum(payload));
  out += payload;
  return out;
}

std::string unseal_checkpoint(const std::string& bytes, const std::string& name) {
  if (bytes.size() < kCheckpointHeaderBytes || std::memcmp(bytes.data(), kCheckpointMagic, sizeof kCheckpointMagic) != 0)
    throw StateError(name + ": not a polydem checkpoint" +
                     (bytes.size() < kCheckpointHeaderBytes ? " (" + std::to_string(bytes.size()) + " bytes, shorter than the header)" : ""));
  const auto version = read_at<std::uint32_t>(bytes, 8);
  if (version != kCheckpointFormat)
    throw StateError(name + ": checkpoint format version " + std::to_string(version) + "; this polydem reads version " +
                     std::to_string(kCheckpointFormat));
  if (read_at<std::uint32_t>(bytes, 12) != kByteOrderMark)
    throw StateError(name + ": written on a machine of the other byte order");
  const auto length = read_at<std::uint64_t>(bytes, 16);
  const std::size_t have = bytes.size() - kCheckpointHeaderBytes;
  if (length != have)
    throw StateError(name + ": " + (have < length ? "truncated" : "overlong") + " (payload of " + std::to_string(have) +
                     " bytes, the header says " + std::to_string(length) + ")");
  std::string payload = bytes.substr(kCheckpointHeaderBytes);
  if (payload_checksum(payload) != read_at<std::uint64_t>(bytes, 24))
    throw StateError(name + ": checksum mismatch (the file is damaged)");
  return payload;
}

}  // namespace polydem
