#include "sumonav/core/method_id.hpp"

#include <algorithm>
#include <array>

namespace sumonav {

namespace {

constexpr std::array<std::string_view, 6> kReservedIds = {"truth", "id", "run", "runs", "vehicle", "outages"};

bool is_word_char(char c) noexcept { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'); }

}  // namespace

bool is_method_id(std::string_view id) noexcept {
  if (id.empty() || id.front() == '-' || id.back() == '-') return false;
  if (std::find(kReservedIds.begin(), kReservedIds.end(), id) != kReservedIds.end()) return false;
  for (std::size_t i = 0; i < id.size(); ++i) {
    if (id[i] == '-' ? id[i - 1] == '-' : !is_word_char(id[i])) return false;
  }
  return true;
}

std::string method_label(std::string_view id) {
  std::string label(id);
  for (char& c : label) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return label;
}

}  // namespace sumonav
