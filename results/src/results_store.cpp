// write_results_sqlite (a whole RunResults into a fresh file) and read_results_sqlite.

#include "sumonav/results/results_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <tuple>

#include "results_store_db.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/pending_outputs.hpp"
#include "sumonav/results/outage_statistics.hpp"

namespace sumonav::results {

namespace {

using UnitKey = std::pair<int, std::string>;

std::string unit_name(int run, const std::string& vehicle) {
  return "vehicle '" + vehicle + "' of run " + std::to_string(run);
}

/// How a whole RunResults becomes units, after checking that it is in the canonical order
/// read_results_sqlite() gives back (see the header).
struct UnitPlan {
  std::vector<std::int64_t> vehicle_order;  ///< per run.vehicles entry
  std::vector<std::int64_t> failed_order;   ///< per run.failed_units entry
  std::optional<std::uint64_t> done_seed;   ///< every done unit's traffic seed, when known
};

constexpr std::int64_t kUnknownOrder = -1;  // VehicleResult / FailedUnit: "by position"

UnitPlan plan_units(const RunResults& run) {
  UnitPlan plan;
  std::map<UnitKey, std::size_t> vehicle_position;
  using OrderKey = std::tuple<std::int64_t, int, std::string>;
  for (std::size_t i = 0; i < run.vehicles.size(); ++i) {
    const VehicleResult& v = run.vehicles[i];
    const std::string where = "RunResults::vehicles[" + std::to_string(i) + "]";
    if (!vehicle_position.emplace(UnitKey{v.run, v.vehicle}, i).second) {
      throw DataError(where, unit_name(v.run, v.vehicle) + " is listed twice");
    }
    plan.vehicle_order.push_back(v.unit_order == kUnknownOrder ? static_cast<std::int64_t>(i) : v.unit_order);
    if (i > 0 && OrderKey{plan.vehicle_order[i], v.run, v.vehicle} <
                     OrderKey{plan.vehicle_order[i - 1], run.vehicles[i - 1].run, run.vehicles[i - 1].vehicle}) {
      throw DataError(where, unit_name(v.run, v.vehicle) + " with unit_order " + std::to_string(plan.vehicle_order[i]) +
                                 " is out of order: vehicles go by (unit_order, run, vehicle)");
    }
  }
  std::map<UnitKey, std::size_t> failed;
  for (std::size_t j = 0; j < run.failed_units.size(); ++j) {
    const FailedUnit& f = run.failed_units[j];
    const std::string where = "RunResults::failed_units[" + std::to_string(j) + "]";
    if (vehicle_position.count({f.run, f.vehicle}) != 0) {
      throw DataError(where, "failed unit " + unit_name(f.run, f.vehicle) + " is also among the vehicles");
    }
    if (!failed.emplace(UnitKey{f.run, f.vehicle}, j).second) {
      throw DataError(where, "failed unit " + unit_name(f.run, f.vehicle) + " is listed twice");
    }
    plan.failed_order.push_back(f.unit_order == kUnknownOrder ? static_cast<std::int64_t>(run.vehicles.size() + j)
                                                              : f.unit_order);
    if (j > 0 && OrderKey{plan.failed_order[j], f.run, f.vehicle} <
                     OrderKey{plan.failed_order[j - 1], run.failed_units[j - 1].run, run.failed_units[j - 1].vehicle}) {
      throw DataError(where, "failed unit " + unit_name(f.run, f.vehicle) + " with unit_order " +
                                 std::to_string(plan.failed_order[j]) +
                                 " is out of order: failed units go by (unit_order, run, vehicle)");
    }
  }

  std::tuple<std::size_t, std::size_t, int, int> previous{0, 0, 0, 0};
  for (std::size_t k = 0; k < run.outages.size(); ++k) {
    const OutageResult& o = run.outages[k];
    const std::string where = "RunResults::outages[" + std::to_string(k) + "]";
    const auto pos = vehicle_position.find({o.run, o.vehicle});
    if (pos == vehicle_position.end()) {
      throw DataError(where, "outage " + std::to_string(o.id) + " of " + unit_name(o.run, o.vehicle) +
                                 ", which is not in RunResults::vehicles");
    }
    const auto scheme =
        static_cast<std::size_t>(std::find(run.schemes.begin(), run.schemes.end(), o.scheme) - run.schemes.begin());
    const std::tuple<std::size_t, std::size_t, int, int> key{scheme, pos->second, o.id, -o.visible_sats};
    if (k > 0 && key < previous) {
      throw DataError(where, "outage " + std::to_string(o.id) + " of " + unit_name(o.run, o.vehicle) + " (" + o.scheme +
                                 ", " + std::to_string(o.visible_sats) +
                                 " satellites) is out of order: outages go by scheme order, vehicle order, id and "
                                 "visible_sats descending");
    }
    previous = key;
  }

  for (std::size_t k = 0; k < run.tracks.size(); ++k) {
    const Track& t = run.tracks[k];
    if (vehicle_position.count({0, t.vehicle}) == 0) {
      throw DataError("RunResults::tracks[" + std::to_string(k) + "]",
                      "track of vehicle '" + t.vehicle + "', which is not a vehicle of run 0");
    }
  }
  if (!run.sky.empty() && vehicle_position.count({0, run.sky_vehicle}) == 0) {
    throw DataError("RunResults::sky_vehicle", "'" + run.sky_vehicle + "' is not a vehicle of run 0");
  }
  if (run.sky.empty() && !run.sky_vehicle.empty()) {
    throw DataError("RunResults::sky_vehicle", "'" + run.sky_vehicle + "' is named but RunResults::sky is empty");
  }

  // RunResults has no per-vehicle seed: it is known only when the study used a single one.
  if (run.traffic_seeds.size() == 1) plan.done_seed = run.traffic_seeds[0];
  return plan;
}

void remove_quietly(const std::string& file) {
  std::error_code ec;
  std::filesystem::remove(file, ec);
  std::filesystem::remove(file + "-journal", ec);
}

}  // namespace

void write_results_sqlite(const std::string& path, const RunResults& run, const std::string& created_by,
                          const StudyKeys& study) {
  // Checked before anything touches the disk, so bad results leave no file behind.
  store::check_header(run);
  const std::vector<std::string> methods = methods_run(run);
  scheme_statistics(run);
  const UnitPlan plan = plan_units(run);

  // A name no other writer uses, created with the usual permissions (mkstemp's are 0600).
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  const pending_outputs::Guard pending(tmp);
  const pending_outputs::Guard pending_journal(tmp + "-journal");
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    throw Error("cannot create '" + path + "': cannot create a temporary file beside it: " + std::strerror(err) +
                (err == ENOSPC || err == EDQUOT ? " (disk full)" : ""));
  }
  ::close(fd);  // SQLite takes an empty file for a new database.
  try {
    store::Database db(tmp, path, store::Database::Mode::create);
    db.exec("BEGIN", "start the transaction");
    store::create_schema(db);
    {
      store::RowWriter w(db, methods);
      w.header(run, created_by, false);
      w.study(study);
      for (std::size_t i = 0; i < run.vehicles.size(); ++i) {
        const VehicleResult& v = run.vehicles[i];
        w.unit(v.run, v.vehicle, plan.vehicle_order[i], true, plan.done_seed, "");
      }
      for (std::size_t j = 0; j < run.failed_units.size(); ++j) {
        const FailedUnit& f = run.failed_units[j];
        w.unit(f.run, f.vehicle, plan.failed_order[j], false, f.traffic_seed, f.reason);
      }
      for (const VehicleResult& v : run.vehicles) w.vehicle(v);
      for (const OutageResult& o : run.outages) w.outage(o);
      for (const Track& t : run.tracks) w.track(0, t);
      for (const SkyTrack& s : run.sky) w.sky(0, run.sky_vehicle, s);
    }  // the statements are finalised before the close
    db.exec("COMMIT", "commit");
    db.close();
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    remove_quietly(tmp);
    throw Error("cannot move '" + tmp + "' to '" + path + "': " + std::strerror(err));
  }
}

void write_results_sqlite(const std::string& path, const RunResults& run, const std::string& created_by) {
  write_results_sqlite(path, run, created_by, StudyKeys{});
}

StoredResults read_results_sqlite(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw Error("results database '" + path +
                "': cannot read: " + (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
  }
  // Read-write although only read: a store left by a killed process may hold a hot journal,
  // which only a writable connection can roll back.
  store::Database db(path, path, store::Database::Mode::existing);
  const store::Contents c = store::load(db);
  StoredResults out{store::assemble(c), c.study};
  db.close();
  return out;
}

}  // namespace sumonav::results
