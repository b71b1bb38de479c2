// report.html's GNSS availability section of a multi-system run (report_tables.hpp).

#include <cmath>
#include <string>

#include "html_text.hpp"
#include "report_tables.hpp"

namespace sumonav::results::report {
namespace {

using nlohmann::json;

double value(const json& row, const char* key) {
  const json& v = row.at(key);
  return v.is_null() ? std::nan("") : v.get<double>();
}

std::string num(double v, int decimals) { return "<td class=\"num\">" + html::cell(v, decimals) + "</td>"; }

std::string system_label(const std::string& system) {
  if (system == "gps") return "GPS";
  if (system == "galileo") return "Galileo";
  if (system == "beidou") return "BeiDou";
  if (system == "glonass") return "GLONASS";
  if (system == "qzss") return "QZSS";
  if (system == "combined") return "all combined";
  return system;
}

std::string fleet_table(const json& rows) {
  std::string s =
      "<table class=\"availability\"><thead><tr><th>System</th><th>Epochs</th><th>LC fix [%]</th><th>TC aiding "
      "[%]</th><th>Satellites received</th><th>Mean PDOP</th><th>Median PDOP</th></tr></thead><tbody>\n";
  for (const json& r : rows) {
    s += "<tr><td>" + html::escape(system_label(r.at("system").get<std::string>())) + "</td><td class=\"num\">" +
         std::to_string(r.at("epochs").get<long long>()) + "</td>" + num(100.0 * value(r, "lc_fix_share"), 1) +
         num(100.0 * value(r, "tc_aiding_share"), 1) + num(value(r, "mean_received"), 2) +
         num(value(r, "mean_pdop"), 2) + num(value(r, "median_pdop"), 2) + "</tr>\n";
  }
  return s + "</tbody></table>\n";
}

std::string drive_table(const json& vehicles, const json& fleet, bool with_run) {
  std::string s = "<table class=\"availability-drives\"><thead><tr>" +
                  std::string(with_run ? "<th rowspan=\"2\">Run</th>" : "") + "<th rowspan=\"2\">Vehicle</th>";
  std::string second;
  for (const json& r : fleet) {
    s += "<th colspan=\"3\">" + html::escape(system_label(r.at("system").get<std::string>())) + "</th>";
    second += "<th>LC fix [%]</th><th>received</th><th>median PDOP</th>";
  }
  s += "</tr><tr>" + second + "</tr></thead><tbody>\n";
  for (const json& v : vehicles) {
    if (!v.contains("gnss_availability")) continue;
    s += "<tr>";
    if (with_run) s += "<td class=\"num\">" + std::to_string(v.at("run").get<int>()) + "</td>";
    s += "<td>" + html::escape(v.at("vehicle").get<std::string>()) + "</td>";
    for (const json& r : v.at("gnss_availability")) {
      s += num(100.0 * value(r, "lc_fix_share"), 1) + num(value(r, "mean_received"), 2) +
           num(value(r, "median_pdop"), 2);
    }
    s += "</tr>\n";
  }
  return s + "</tbody></table>\n";
}

}  // namespace

std::string gnss_availability_section(const json& summary, bool with_run) {
  if (!summary.contains("gnss_availability")) return "";
  const json& fleet = summary.at("gnss_availability");
  return "<section id=\"gnss-availability\"><h2>GNSS availability</h2>\n<p class=\"note\">Over the receiver's epochs "
         "of every drive, with the scenario's zones and before any study outage: the share of epochs with a loosely "
         "coupled fix (three satellites plus one per system received, one receiver clock each, and a PDOP within the "
         "receiver's max_pdop; a system alone needs four of its own), the share with tightly coupled aiding (at least "
         "one "
         "satellite), the satellites received, and the PDOP over the epochs with one (combined: one clock per "
         "system; a system alone: its own satellites). The fleet's median PDOP is the median of the drives' "
         "medians.</p>\n" +
         fleet_table(fleet) + "<h3>Per drive</h3>\n" + drive_table(summary.at("vehicles"), fleet, with_run) +
         "</section>\n";
}

}  // namespace sumonav::results::report
