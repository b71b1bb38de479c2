#pragma once
// The spelling of a navigation method's id, shared by the method registry (nav), every
// results writer and reader (results) and the scenario loader: one definition, so a method the
// registry accepts is one every output can carry.

#include <string>
#include <string_view>

namespace sumonav {

/// True when `id` is a method id: one or more words of [a-z0-9] joined by single '-'
/// ("kf", "kf-pci"), other than the reserved "truth" (the truth tracks) and "id", "run",
/// "runs", "vehicle", "outages" (keys of summary.json objects that hold per-method keys).
bool is_method_id(std::string_view id) noexcept;

/// The method's name for people: its id in upper case ("KF", "KF-PCI").
std::string method_label(std::string_view id);

}  // namespace sumonav
