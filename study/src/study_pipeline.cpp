#include "sumonav/study/study_pipeline.hpp"

namespace sumonav::study {

sim::PipelineConfig pipeline_config(const scenarios::Scenario& s) {
  sim::PipelineConfig c;
  sim::NavSessionConfig& n = c.nav;
  static_cast<sim::NavSettings&>(n) = s.nav;
  n.max_pdop = s.gnss.receiver.max_pdop;
  n.track_rate_hz = s.outputs.tracks || s.outputs.report ? s.outputs.track_rate_hz : 0.0;
  n.seed = s.seed;
  c.explicit_outages = s.outages;
  c.auto_outages = s.auto_outages;
  return c;
}

}  // namespace sumonav::study
