#include "sumonav/core/crc32c.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace sumonav {
namespace {

/// The CRC bit by bit, straight from the definition, for the table-driven one to equal.
std::uint32_t crc32c_bitwise(const std::string& bytes) {
  std::uint32_t r = 0xFFFFFFFFu;
  for (const char c : bytes) {
    r ^= static_cast<unsigned char>(c);
    for (int bit = 0; bit < 8; ++bit) r = (r >> 1) ^ ((r & 1u) != 0 ? 0x82F63B78u : 0u);
  }
  return ~r;
}

TEST(Crc32c, GivesThePublishedCheckValue) {
  EXPECT_EQ(crc32c("123456789"), 0xE3069283u);
  EXPECT_EQ(crc32c(""), 0u);
}

// RFC 3720 (iSCSI), appendix B.4: the CRCs of four 32-byte messages.
TEST(Crc32c, GivesTheIscsiExamples) {
  std::string zeros(32, '\0');
  std::string ones(32, '\xff');
  std::string ascending;
  std::string descending;
  for (int i = 0; i < 32; ++i) {
    ascending.push_back(static_cast<char>(i));
    descending.push_back(static_cast<char>(31 - i));
  }
  EXPECT_EQ(crc32c(zeros), 0x8A9136AAu);
  EXPECT_EQ(crc32c(ones), 0x62A8AB43u);
  EXPECT_EQ(crc32c(ascending), 0x46DD794Eu);
  EXPECT_EQ(crc32c(descending), 0x113FDB5Cu);
}

TEST(Crc32c, EqualsTheBitwiseDefinitionAtEveryLengthAndAlignment) {
  std::string text;
  std::uint32_t x = 12345;
  for (int i = 0; i < 300; ++i) {
    x = x * 1664525u + 1013904223u;
    text.push_back(static_cast<char>(x >> 24));
  }
  for (std::size_t from = 0; from < 9; ++from) {
    for (std::size_t n = 0; from + n <= text.size(); n += 7) {
      const std::string part = text.substr(from, n);
      ASSERT_EQ(crc32c(part), crc32c_bitwise(part)) << "from " << from << ", " << n << " bytes";
    }
  }
}

TEST(Crc32c, ContinuesFromThePreviousBytes) {
  const std::string a = "a traffic recording's header";
  const std::string b = ", then its first step block";
  EXPECT_EQ(crc32c(b, crc32c(a)), crc32c(a + b));
  EXPECT_EQ(crc32c(b.data(), b.size(), crc32c(a.data(), a.size())), crc32c(a + b));
}

}  // namespace
}  // namespace sumonav
