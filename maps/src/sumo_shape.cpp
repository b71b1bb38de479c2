#include "sumo_shape.hpp"

#include <cmath>
#include <optional>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"

namespace sumonav::maps::detail {
namespace {

// SUMO writes an optional '+' that std::from_chars (and so core's parser) does not take.
bool parse_number(std::string_view text, double& out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const std::optional<double> v = parse_finite_number(text);
  if (v) out = *v;
  return v.has_value();
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

std::vector<ShapePoint> parse_shape_points(const XmlScanner& xml, const XmlAttribute& shape, const std::string& what) {
  std::vector<ShapePoint> out;
  const std::string& s = shape.value;
  std::size_t k = 0;
  while (k < s.size()) {
    while (k < s.size() && is_space(s[k])) ++k;
    if (k >= s.size()) break;
    std::size_t e = k;
    while (e < s.size() && !is_space(s[e])) ++e;
    const std::string_view token(s.data() + k, e - k);
    const std::size_t c1 = token.find(',');
    const std::size_t c2 = c1 == std::string_view::npos ? c1 : token.find(',', c1 + 1);
    const std::size_t c3 = c2 == std::string_view::npos ? c2 : token.find(',', c2 + 1);
    ShapePoint p;
    p.token = token;
    double z = 0.0;
    const bool ok = c1 != std::string_view::npos && c3 == std::string_view::npos &&
                    parse_number(token.substr(0, c1), p.a) &&
                    parse_number(token.substr(c1 + 1, c2 == std::string_view::npos ? c2 : c2 - c1 - 1), p.b) &&
                    (c2 == std::string_view::npos || parse_number(token.substr(c2 + 1), z));
    if (!ok) {
      throw DataError(xml.where(shape.line), what + " shape point '" + std::string(token) +
                                                 "' is not \"x,y\" or \"x,y,z\" with finite numbers");
    }
    out.push_back(p);
    k = e;
  }
  return out;
}

}  // namespace sumonav::maps::detail
