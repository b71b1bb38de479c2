#pragma once
// The CSV files `sumonav sensors` writes (docs/formats.md "Sensor files"), one writer per
// file kind, streaming rows as the measurements come. Column names carry units; times are
// scenario seconds (t_s) plus GPS week and time of week where absolute time matters.
// Every file has, beside the measurement, its true error, which the simulator knows exactly.

#include <ostream>
#include <string>

#include "sumonav/core/gps_time.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/sensors/imu_model.hpp"
#include "sumonav/sensors/odometer_model.hpp"

namespace sumonav::sensors {

/// Column headers (no trailing newline), shared with the readers of these formats.
extern const char* const kImuCsvHeader;
extern const char* const kOdoCsvHeader;
extern const char* const kGnssObsCsvHeader;
extern const char* const kGnssFixCsvHeader;
/// `truth_<id>.csv` (docs/formats.md "Truth trajectory"); read back by read_truth_log.
extern const char* const kTruthCsvHeader;

/// Name of a signal path or missing reason as the `label` column writes it: los, nlos,
/// blocked, below_mask, weak, no_signal, outage.
const char* label_name(SignalPath path);
const char* label_name(NotReceivedReason reason);

class ImuCsvWriter {
 public:
  explicit ImuCsvWriter(std::ostream& out);
  void write(const ImuSample& sample, const ImuTrueError& error);

 private:
  std::ostream& out_;
  std::string line_;
};

class OdoCsvWriter {
 public:
  explicit OdoCsvWriter(std::ostream& out);
  void write(const OdoSample& sample, const OdoTrueError& error);

 private:
  std::ostream& out_;
  std::string line_;
};

/// One row per satellite above the horizon per epoch: received ones with their
/// measurements, the others with their label and empty measurement cells.
class GnssObsCsvWriter {
 public:
  explicit GnssObsCsvWriter(std::ostream& out);
  void write(const GnssEpoch& epoch, const GpsTime& t_gps);

 private:
  std::ostream& out_;
  std::string line_;
};

/// One row per epoch: the receiver's fix (empty cells when invalid) and its error against
/// the truth at that epoch.
class GnssFixCsvWriter {
 public:
  explicit GnssFixCsvWriter(std::ostream& out);
  void write(const GnssEpoch& epoch, const GpsTime& t_gps, const TruthSample& truth);

 private:
  std::ostream& out_;
  std::string line_;
};

/// One row per truth sample: position, ENU velocity, attitude, body rates and specific force,
/// forward speed (`sumonav truth`, `sumonav sensors --with-truth`).
class TruthCsvWriter {
 public:
  explicit TruthCsvWriter(std::ostream& out);
  void write(const TruthSample& sample);

 private:
  std::ostream& out_;
  std::string line_;
};

}  // namespace sumonav::sensors
