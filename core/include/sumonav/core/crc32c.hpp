#pragma once
// CRC-32C (Castagnoli): polynomial 0x1EDC6F41 (reflected 0x82F63B78), initial value and final
// XOR 0xFFFFFFFF, bits taken least significant first; the CRC of iSCSI (RFC 3720), ext4 and
// SSE4.2's crc32 instruction. Check value: crc32c("123456789") = 0xE3069283. It detects every
// error of an odd number of bits and every burst of up to 32 bits in a message of any length.
// Used for the checksums of traffic recordings and of the work store's blobs.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sumonav {

/// The CRC-32C of `size` bytes at `data`, continuing from `crc`, the CRC of the bytes before
/// them (0 for none): crc32c(b, nb, crc32c(a, na)) is the CRC of a followed by b. Table-driven,
/// eight bytes per step; the same value on every platform.
std::uint32_t crc32c(const void* data, std::size_t size, std::uint32_t crc = 0) noexcept;

/// The same for the bytes of `bytes`.
inline std::uint32_t crc32c(std::string_view bytes, std::uint32_t crc = 0) noexcept {
  return crc32c(bytes.data(), bytes.size(), crc);
}

}  // namespace sumonav
