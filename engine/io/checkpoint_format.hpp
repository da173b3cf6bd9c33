#pragma once
// The bytes of one checkpoint file: a fixed header, then the payload (Simulation::save_state
// behind the case's commands).
//
//   offset  0  8 bytes   magic "PDEMCKPT"
//           8  u32       format version (kCheckpointFormat)
//          12  u32       0x01020304 in the writer's byte order (payload values are native)
//          16  u64       payload length in bytes
//          24  u64       FNV-1a 64 of the payload
//          32  payload
//
// A file cut short, grown, or with any payload byte changed fails unseal with a message that
// says which.
#include <cstdint>
#include <string>

namespace polydem {

inline constexpr char kCheckpointMagic[8] = {'P', 'D', 'E', 'M', 'C', 'K', 'P', 'T'};
// 2: a contact's tangential spring is one number (its stretch along the tangent), not a vector.
inline constexpr std::uint32_t kCheckpointFormat = 2;
inline constexpr std::size_t kCheckpointHeaderBytes = 32;

std::uint64_t payload_checksum(const std::string& payload);

std::string seal_checkpoint(const std::string& payload);
// The payload of a sealed file; throws StateError saying what is wrong ("truncated: 1200 of
// 4096 bytes", "checksum mismatch", ...), `name` naming the file.
std::string unseal_checkpoint(const std::string& file_bytes, const std::string& name);

}  // namespace polydem
