#include "sumonav/results/regression.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/results/outage_statistics.hpp"

namespace sumonav::results {

namespace {

constexpr const char* kFormat = "sumonav-baseline";
constexpr int kVersion = 2;

using KeyTuple = std::tuple<int, std::string, std::string, int, int, std::string>;

KeyTuple tuple_of(const MetricKey& k) { return {k.run, k.scheme, k.vehicle, k.outage, k.visible_sats, k.method}; }

bool key_less(const OutageMetric& a, const OutageMetric& b) { return tuple_of(a.key) < tuple_of(b.key); }

// ---------------------------------------------------------------------------------------------
// results.sqlite, read only.

class ReadOnlyDatabase {
 public:
  explicit ReadOnlyDatabase(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      throw DataError(path, std::filesystem::exists(path, ec) ? "not a file" : "no such file");
    }
    const int rc = sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr);
    if (rc != SQLITE_OK) {
      const std::string msg = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
      sqlite3_close(db_);
      db_ = nullptr;
      throw DataError(path, "cannot open the SQLite database: " + msg);
    }
  }
  ~ReadOnlyDatabase() { sqlite3_close(db_); }
  ReadOnlyDatabase(const ReadOnlyDatabase&) = delete;
  ReadOnlyDatabase& operator=(const ReadOnlyDatabase&) = delete;

  [[noreturn]] void fail(const std::string& what) const { throw DataError(path_, what + ": " + sqlite3_errmsg(db_)); }
  sqlite3* handle() const noexcept { return db_; }
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

class Statement {
 public:
  Statement(const ReadOnlyDatabase& db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db.handle(), sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      db.fail("cannot read the outage_metrics view");
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  /// True while a row is available.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) {
      ++row_;
      return true;
    }
    if (rc != SQLITE_DONE) db_.fail("cannot read the outage_metrics view");
    return false;
  }
  long long integer(int col) const {
    if (sqlite3_column_type(stmt_, col) != SQLITE_INTEGER) bad(col, "an integer");
    return static_cast<long long>(sqlite3_column_int64(stmt_, col));
  }
  std::string text(int col) const {
    if (sqlite3_column_type(stmt_, col) != SQLITE_TEXT) bad(col, "text");
    const unsigned char* t = sqlite3_column_text(stmt_, col);
    return {reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col))};
  }
  /// NaN for NULL.
  double real(int col) const {
    const int type = sqlite3_column_type(stmt_, col);
    if (type == SQLITE_NULL) return std::nan("");
    if (type != SQLITE_FLOAT && type != SQLITE_INTEGER) bad(col, "a number or NULL");
    return sqlite3_column_double(stmt_, col);
  }

 private:
  [[noreturn]] void bad(int col, const char* expected) const {
    throw DataError(db_.path(), "outage_metrics row " + std::to_string(row_) + " column '" +
                                    sqlite3_column_name(stmt_, col) + "': expected " + expected);
  }
  const ReadOnlyDatabase& db_;
  sqlite3_stmt* stmt_ = nullptr;
  long long row_ = 0;
};

int int_of(long long v, const std::string& where, const char* column) {
  if (v < INT32_MIN || v > INT32_MAX)
    throw DataError(where, std::string(column) + " out of range: " + std::to_string(v));
  return static_cast<int>(v);
}

// ---------------------------------------------------------------------------------------------
// Baseline JSON.

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

// Field readers of one object: each names "<place>.<field>" in its message.
class Fields {
 public:
  Fields(const nlohmann::json& object, std::string where, std::string place, std::initializer_list<const char*> allowed)
      : j_(object), where_(std::move(where)), place_(std::move(place)) {
    if (!j_.is_object()) fail(place_, "must be an object");
    const std::set<std::string> names(allowed.begin(), allowed.end());
    for (const auto& [name, value] : j_.items()) {
      if (names.count(name) == 0) fail(place_, "unknown field '" + name + "'");
    }
  }
  const nlohmann::json& get(const char* field) const {
    const auto it = j_.find(field);
    if (it == j_.end()) fail(name(field), "missing");
    return *it;
  }
  std::string text(const char* field) const {
    const nlohmann::json& v = get(field);
    if (!v.is_string()) fail(name(field), "must be a string, got " + v.dump());
    return v.get<std::string>();
  }
  long long integer(const char* field, long long lo, long long hi) const {
    const nlohmann::json& v = get(field);
    if (v.is_number_unsigned() && v.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi)) {
      const auto x = static_cast<long long>(v.get<std::uint64_t>());
      if (x >= lo) return x;
    } else if (v.is_number_integer() && !v.is_number_unsigned()) {
      const auto x = v.get<long long>();
      if (x >= lo && x <= hi) return x;
    }
    fail(name(field),
         "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v.dump());
  }
  std::uint64_t unsigned_integer(const char* field) const {
    const nlohmann::json& v = get(field);
    if (!v.is_number_unsigned()) fail(name(field), "must be an integer >= 0, got " + v.dump());
    return v.get<std::uint64_t>();
  }
  /// NaN for null.
  double real(const char* field) const {
    const nlohmann::json& v = get(field);
    if (v.is_null()) return std::nan("");
    if (!v.is_number()) fail(name(field), "must be a number or null, got " + v.dump());
    return v.get<double>();
  }
  const std::string& where() const noexcept { return where_; }

 private:
  std::string name(const char* field) const { return place_.empty() ? field : place_ + "." + field; }
  [[noreturn]] void fail(const std::string& what, const std::string& message) const {
    throw DataError(where_, (what.empty() ? "" : what + ": ") + message);
  }
  const nlohmann::json& j_;
  std::string where_;
  std::string place_;
};

// ---------------------------------------------------------------------------------------------
// Comparison.

ComparisonRow make_row(const std::string& key, const char* metric, double base, double cur) {
  ComparisonRow r;
  r.key = key;
  r.metric = metric;
  r.baseline = base;
  r.current = cur;
  if (std::isfinite(r.baseline) && std::isfinite(r.current)) {
    r.abs_diff = std::fabs(r.current - r.baseline);
    if (r.baseline != 0.0) r.rel_diff = r.abs_diff / std::fabs(r.baseline);
  }
  return r;
}

class Rows {
 public:
  Rows(Comparison& c, const Tolerance& t) : c_(c), t_(t) {}
  void value(const std::string& key, const char* metric, double base, double cur) {
    ComparisonRow r = make_row(key, metric, base, cur);
    r.status = within_tolerance(base, cur, t_) ? ComparisonRow::Status::ok : ComparisonRow::Status::differs;
    add(std::move(r));
  }
  void exact(const std::string& key, const char* metric, long long base, long long cur) {
    ComparisonRow r = make_row(key, metric, static_cast<double>(base), static_cast<double>(cur));
    r.status = base == cur ? ComparisonRow::Status::ok : ComparisonRow::Status::differs;
    add(std::move(r));
  }
  void absent(const std::string& key, bool missing) {
    ComparisonRow r = make_row(key, "*", std::nan(""), std::nan(""));
    r.status = missing ? ComparisonRow::Status::missing : ComparisonRow::Status::extra;
    ++(missing ? c_.missing : c_.extra);
    c_.rows.push_back(std::move(r));
  }

 private:
  void add(ComparisonRow&& r) {
    ++c_.compared;
    if (!r.ok()) ++c_.differing;
    c_.rows.push_back(std::move(r));
  }
  Comparison& c_;
  const Tolerance& t_;
};

// A {method id: number or null} object; nlohmann::json iterates it by key, so by id.
std::vector<std::pair<std::string, double>> method_numbers(const Fields& f, const char* field,
                                                           const std::string& place) {
  const nlohmann::json& j = f.get(field);
  const std::string name = place + "." + field;
  if (!j.is_object()) throw DataError(f.where(), name + ": must be an object keyed by method id, got " + j.dump());
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [id, v] : j.items()) {
    if (!is_method_id(id)) throw DataError(f.where(), name + ": '" + id + "' is not a method id");
    if (!v.is_null() && !v.is_number()) {
      throw DataError(f.where(), name + "." + id + ": must be a number or null, got " + v.dump());
    }
    out.emplace_back(id, v.is_null() ? std::nan("") : v.get<double>());
  }
  return out;
}

// An average's rms_2d_m per method and improvement_pct per method but the baseline.
std::vector<MethodAverage> method_averages(const Fields& f, const std::string& place) {
  std::vector<MethodAverage> out;
  for (const auto& [id, rms] : method_numbers(f, "rms_2d_m", place)) out.push_back({id, rms, std::nan("")});
  const std::vector<std::pair<std::string, double>> improvements = method_numbers(f, "improvement_pct", place);
  std::size_t matched = 0;
  for (MethodAverage& m : out) {
    if (m.method == kBaselineMethod) continue;
    const auto it =
        std::find_if(improvements.begin(), improvements.end(), [&](const auto& p) { return p.first == m.method; });
    if (it == improvements.end()) throw DataError(f.where(), place + ".improvement_pct." + m.method + ": missing");
    m.improvement_pct = it->second;
    ++matched;
  }
  if (matched != improvements.size()) {
    throw DataError(f.where(), place + ".improvement_pct: holds a method that is the baseline (" +
                                   std::string(kBaselineMethod) + ") or not in rms_2d_m");
  }
  return out;
}

// Each method's averages under "<scheme>/average/<method>", methods by id.
void compare_method_averages(Rows& rows, const std::string& key, const SchemeAverages& baseline,
                             const SchemeAverages& current) {
  std::map<std::string, std::pair<const MethodAverage*, const MethodAverage*>> methods;
  for (const MethodAverage& m : baseline.methods) methods[m.method].first = &m;
  for (const MethodAverage& m : current.methods) methods[m.method].second = &m;
  for (const auto& [id, pair] : methods) {
    const auto& [b, cur] = pair;
    const std::string method_key = key + "/" + id;
    if (b == nullptr || cur == nullptr) {
      rows.absent(method_key, cur == nullptr);
      continue;
    }
    rows.value(method_key, "rms_2d_m", b->rms_2d_m, cur->rms_2d_m);
    if (id != kBaselineMethod) rows.value(method_key, "improvement_pct", b->improvement_pct, cur->improvement_pct);
  }
}

void check_tolerance(double v, const char* name) {
  if (!std::isfinite(v) || v < 0.0) {
    throw ConfigError(name, "must be a finite number >= 0, got " + std::to_string(v));
  }
}

}  // namespace

std::string key_text(const MetricKey& k) {
  return std::to_string(k.run) + "/" + k.scheme + "/" + k.vehicle + "/o" + std::to_string(k.outage) + "/" +
         std::to_string(k.visible_sats) + "sat/" + k.method;
}

std::vector<OutageMetric> read_outage_metrics(const std::string& path) {
  const ReadOnlyDatabase db(path);
  Statement st(db,
               "SELECT run, scheme, vehicle, outage, visible_sats, method, rms_2d_m, max_2d_m, end_2d_m, samples "
               "FROM outage_metrics");
  std::vector<OutageMetric> out;
  while (st.step()) {
    OutageMetric m;
    m.key.run = int_of(st.integer(0), path, "run");
    m.key.scheme = st.text(1);
    m.key.vehicle = st.text(2);
    m.key.outage = int_of(st.integer(3), path, "outage");
    m.key.visible_sats = int_of(st.integer(4), path, "visible_sats");
    m.key.method = st.text(5);
    m.rms_2d_m = st.real(6);
    m.max_2d_m = st.real(7);
    m.end_2d_m = st.real(8);
    m.samples = st.integer(9);
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<SchemeAverages> scheme_averages(const std::vector<OutageMetric>& metrics) {
  // Per scheme, the outages (run, vehicle, outage, visible_sats) in key order with each
  // method's statistics, and the methods present.
  using OutageKey = std::tuple<int, std::string, int, int>;
  struct SchemeOutages {
    std::map<OutageKey, OutageResult> outages;
    std::set<std::string> methods;
  };
  std::map<std::string, SchemeOutages> schemes;
  for (const OutageMetric& m : metrics) {
    if (!is_method_id(m.key.method)) {
      throw DataError(key_text(m.key), "'" + m.key.method + "' is not a method id");
    }
    SchemeOutages& s = schemes[m.key.scheme];
    OutageResult& o = s.outages[OutageKey{m.key.run, m.key.vehicle, m.key.outage, m.key.visible_sats}];
    MethodOutageMetrics stats;
    stats.method = m.key.method;
    stats.rms_2d_m = m.rms_2d_m;
    stats.max_2d_m = m.max_2d_m;
    stats.end_2d_m = m.end_2d_m;
    stats.samples = m.samples > INT32_MAX ? INT32_MAX : static_cast<int>(m.samples);
    o.methods.push_back(std::move(stats));
    s.methods.insert(m.key.method);
  }
  std::vector<SchemeAverages> out;
  for (const auto& [scheme, s] : schemes) {
    std::vector<const OutageResult*> group;
    for (const auto& [key, o] : s.outages) group.push_back(&o);
    const GroupAverage g = average_outages(group, std::vector<std::string>(s.methods.begin(), s.methods.end()));
    out.push_back({scheme, g.outages, g.outages_scored, g.methods});
  }
  return out;
}

Baseline make_baseline(const std::string& scenario, std::uint64_t seed, const std::string& created_by,
                       std::vector<OutageMetric> metrics) {
  std::sort(metrics.begin(), metrics.end(), key_less);
  for (std::size_t i = 1; i < metrics.size(); ++i) {
    if (tuple_of(metrics[i - 1].key) == tuple_of(metrics[i].key)) {
      throw DataError(key_text(metrics[i].key), "metric key listed twice");
    }
  }
  Baseline b;
  b.scenario = scenario;
  b.seed = seed;
  b.created_by = created_by;
  b.averages = scheme_averages(metrics);
  b.metrics = std::move(metrics);
  return b;
}

std::string baseline_json(const Baseline& b) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["scenario"] = b.scenario;
  j["seed"] = b.seed;
  j["created_by"] = b.created_by;
  j["metrics"] = nlohmann::ordered_json::array();
  for (const OutageMetric& m : b.metrics) {
    nlohmann::ordered_json r;
    r["run"] = m.key.run;
    r["scheme"] = m.key.scheme;
    r["vehicle"] = m.key.vehicle;
    r["outage"] = m.key.outage;
    r["visible_sats"] = m.key.visible_sats;
    r["method"] = m.key.method;
    r["rms_2d_m"] = number_or_null(m.rms_2d_m);
    r["max_2d_m"] = number_or_null(m.max_2d_m);
    r["end_2d_m"] = number_or_null(m.end_2d_m);
    r["samples"] = m.samples;
    j["metrics"].push_back(std::move(r));
  }
  j["averages"] = nlohmann::ordered_json::array();
  for (const SchemeAverages& a : b.averages) {
    nlohmann::ordered_json r;
    r["scheme"] = a.scheme;
    r["outages"] = a.outages;
    r["outages_scored"] = a.outages_scored;
    r["rms_2d_m"] = nlohmann::ordered_json::object();
    r["improvement_pct"] = nlohmann::ordered_json::object();
    for (const MethodAverage& m : a.methods) {
      r["rms_2d_m"][m.method] = number_or_null(m.rms_2d_m);
      if (m.method != kBaselineMethod) r["improvement_pct"][m.method] = number_or_null(m.improvement_pct);
    }
    j["averages"].push_back(std::move(r));
  }
  return j.dump(2) + "\n";
}

Baseline parse_baseline(const std::string& text, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond a double (1e999).
    throw DataError(where, std::string("not a JSON file: ") + e.what());
  }
  const Fields top(j, where, "", {"format", "version", "scenario", "seed", "created_by", "metrics", "averages"});
  const std::string format = top.text("format");
  if (format != kFormat) {
    throw DataError(where, "format: expected \"" + std::string(kFormat) + "\", got \"" + format + "\"");
  }
  const long long version = top.integer("version", 0, INT32_MAX);
  if (version == 1) {
    throw DataError(where,
                    "version 1 was written before method ids (\"kf_pci\" is now \"kf-pci\" and the averages "
                    "are keyed by method): regenerate it with sumonav regress --update");
  }
  if (version != kVersion) {
    throw DataError(where, "version " + std::to_string(version) + " is not supported (this program reads version " +
                               std::to_string(kVersion) + ")");
  }
  Baseline b;
  b.scenario = top.text("scenario");
  b.seed = top.unsigned_integer("seed");
  b.created_by = top.text("created_by");
  const nlohmann::json& metrics = top.get("metrics");
  if (!metrics.is_array()) throw DataError(where, "metrics: must be an array");
  std::set<KeyTuple> seen;
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    const Fields f(metrics[i], where, "metrics[" + std::to_string(i) + "]",
                   {"run", "scheme", "vehicle", "outage", "visible_sats", "method", "rms_2d_m", "max_2d_m", "end_2d_m",
                    "samples"});
    OutageMetric m;
    m.key.run = static_cast<int>(f.integer("run", 0, INT32_MAX));
    m.key.scheme = f.text("scheme");
    m.key.vehicle = f.text("vehicle");
    m.key.outage = static_cast<int>(f.integer("outage", INT32_MIN, INT32_MAX));
    m.key.visible_sats = static_cast<int>(f.integer("visible_sats", 0, INT32_MAX));
    m.key.method = f.text("method");
    m.rms_2d_m = f.real("rms_2d_m");
    m.max_2d_m = f.real("max_2d_m");
    m.end_2d_m = f.real("end_2d_m");
    m.samples = f.integer("samples", 0, INT64_MAX);
    if (!seen.insert(tuple_of(m.key)).second) {
      throw DataError(where, "metrics[" + std::to_string(i) + "]: key " + key_text(m.key) + " listed twice");
    }
    b.metrics.push_back(std::move(m));
  }
  std::sort(b.metrics.begin(), b.metrics.end(), key_less);
  const nlohmann::json& averages = top.get("averages");
  if (!averages.is_array()) throw DataError(where, "averages: must be an array");
  std::set<std::string> schemes;
  for (std::size_t i = 0; i < averages.size(); ++i) {
    const std::string place = "averages[" + std::to_string(i) + "]";
    const Fields f(averages[i], where, place, {"scheme", "outages", "outages_scored", "rms_2d_m", "improvement_pct"});
    SchemeAverages a;
    a.scheme = f.text("scheme");
    a.outages = f.integer("outages", 0, INT64_MAX);
    a.outages_scored = f.integer("outages_scored", 0, INT64_MAX);
    a.methods = method_averages(f, place);
    if (!schemes.insert(a.scheme).second) {
      throw DataError(where, "averages[" + std::to_string(i) + "]: scheme '" + a.scheme + "' listed twice");
    }
    b.averages.push_back(std::move(a));
  }
  std::sort(b.averages.begin(), b.averages.end(),
            [](const SchemeAverages& x, const SchemeAverages& y) { return x.scheme < y.scheme; });
  return b;
}

Baseline read_baseline(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw DataError(path, "no such baseline file");
  if (std::filesystem::is_directory(path, ec)) throw DataError(path, "is a folder, not a baseline file");
  return parse_baseline(read_file(path), path);
}

bool within_tolerance(double baseline, double current, const Tolerance& t) noexcept {
  if (std::isnan(baseline) || std::isnan(current)) return std::isnan(baseline) && std::isnan(current);
  if (std::isinf(baseline) || std::isinf(current)) return baseline == current;
  return std::fabs(current - baseline) <= t.atol + t.rtol * std::fabs(baseline);
}

Comparison compare_baselines(const Baseline& baseline, const Baseline& current, const Tolerance& tolerance) {
  check_tolerance(tolerance.rtol, "rtol");
  check_tolerance(tolerance.atol, "atol");
  Comparison c;
  Rows rows(c, tolerance);

  std::map<KeyTuple, std::pair<const OutageMetric*, const OutageMetric*>> keys;
  for (const OutageMetric& m : baseline.metrics) keys[tuple_of(m.key)].first = &m;
  for (const OutageMetric& m : current.metrics) keys[tuple_of(m.key)].second = &m;
  for (const auto& [k, pair] : keys) {
    const auto& [b, cur] = pair;
    const std::string key = key_text(b != nullptr ? b->key : cur->key);
    if (b == nullptr || cur == nullptr) {
      rows.absent(key, cur == nullptr);
      continue;
    }
    rows.value(key, "rms_2d_m", b->rms_2d_m, cur->rms_2d_m);
    rows.value(key, "max_2d_m", b->max_2d_m, cur->max_2d_m);
    rows.value(key, "end_2d_m", b->end_2d_m, cur->end_2d_m);
    rows.exact(key, "samples", b->samples, cur->samples);
  }

  std::map<std::string, std::pair<const SchemeAverages*, const SchemeAverages*>> schemes;
  for (const SchemeAverages& a : baseline.averages) schemes[a.scheme].first = &a;
  for (const SchemeAverages& a : current.averages) schemes[a.scheme].second = &a;
  for (const auto& [scheme, pair] : schemes) {
    const auto& [b, cur] = pair;
    const std::string key = scheme + "/average";
    if (b == nullptr || cur == nullptr) {
      rows.absent(key, cur == nullptr);
      continue;
    }
    rows.exact(key, "outages", b->outages, cur->outages);
    rows.exact(key, "outages_scored", b->outages_scored, cur->outages_scored);
    compare_method_averages(rows, key, *b, *cur);
  }
  return c;
}

}  // namespace sumonav::results
